/**
 * Every error this client throws is a {@link ShapespaceError}:
 *
 * - {@link APIError}: the service answered with an error status (a problem+json body, RFC 9457);
 * - {@link StreamError}: a morph stream that started (200) but did not finish: it ended without
 *   its end record, carried an error record, or broke the wire format;
 * - {@link TransportError}: no answer at all (network failure, DNS, refused connection) or an
 *   aborted request (`aborted` is true, `cause` is the signal's reason).
 */

/** One entry of a problem's `errors` list. */
export interface FieldError {
  field: string | null;
  loc: Array<string | number>;
  message: string;
  index: number | null;
}

/** An RFC 9457 problem details body as the service writes it. */
export interface Problem {
  type: string;
  title: string;
  status: number;
  detail: string;
  instance?: string | null;
  errors?: FieldError[];
  [key: string]: unknown;
}

/** The error record that ends a stream which failed after its first byte. */
export interface ErrorRecord {
  type: "error";
  status: number;
  title: string;
  detail: string;
}

/** Base class of every error thrown by this client. */
export class ShapespaceError extends Error {
  constructor(message: string, options?: { cause?: unknown }) {
    super(message, options);
    this.name = "ShapespaceError";
  }
}

/** The service refused the request: an HTTP error status, usually with problem details. */
export class APIError extends ShapespaceError {
  /** HTTP status, e.g. 422. */
  readonly status: number;
  /** The problem's title (or the HTTP status text when the body is not a problem). */
  readonly title: string;
  /** What is wrong and where. */
  readonly detail: string;
  /** The top-level request field of the first error, e.g. "pose0" (undefined when none is named). */
  readonly field: string | undefined;
  /** The index of the offending element (point, face, joint) of the first error, when there is one. */
  readonly index: number | undefined;
  /** The problem type URI, e.g. "urn:shapespace:problem:invalid-request". */
  readonly type: string | undefined;
  /** The parsed problem+json body; undefined when the body was not a problem (a proxy's HTML page). */
  readonly problem: Problem | undefined;
  /** The per-field errors of the problem (empty when none). */
  readonly errors: FieldError[];

  constructor(status: number, title: string, detail: string, problem?: Problem) {
    super(`${status} ${title}: ${detail}`);
    this.name = "APIError";
    this.status = status;
    this.title = title;
    this.detail = detail;
    this.problem = problem;
    this.errors = Array.isArray(problem?.errors) ? problem.errors : [];
    const first = this.errors[0];
    this.field = first?.field ?? undefined;
    this.index = first?.index ?? undefined;
    this.type = typeof problem?.type === "string" ? problem.type : undefined;
  }
}

/** Why a stream failed. */
export type StreamErrorReason =
  /** the body ended (or the connection broke) before the end record */
  | "truncated"
  /** the service sent an error record: decoding failed after the stream started */
  | "error-record"
  /** the bytes do not follow the NDJSON or SSF1 format */
  | "protocol";

/** A morph stream started but did not end with its end record. */
export class StreamError extends ShapespaceError {
  readonly reason: StreamErrorReason;
  /** Frames delivered before the failure. */
  readonly framesReceived: number;
  /** From the error record, when the service sent one. */
  readonly status: number | undefined;
  readonly title: string | undefined;
  readonly detail: string | undefined;
  readonly record: ErrorRecord | undefined;

  constructor(reason: StreamErrorReason, message: string, framesReceived: number,
              options?: { record?: ErrorRecord; cause?: unknown }) {
    super(message, options?.cause === undefined ? undefined : { cause: options.cause });
    this.name = "StreamError";
    this.reason = reason;
    this.framesReceived = framesReceived;
    this.record = options?.record;
    this.status = options?.record?.status;
    this.title = options?.record?.title;
    this.detail = options?.record?.detail;
  }
}

/** The request got no HTTP answer (network failure), or it was aborted through its signal. */
export class TransportError extends ShapespaceError {
  /** True when the request was cancelled through an AbortSignal (`cause` is the abort reason). */
  readonly aborted: boolean;

  constructor(message: string, aborted: boolean, cause?: unknown) {
    super(message, cause === undefined ? undefined : { cause });
    this.name = "TransportError";
    this.aborted = aborted;
  }
}
