/**
 * {@link MorphStream}: the frames of one morph as an async iterable, read from a fetch
 * `ReadableStream` chunk by chunk with the NDJSON or f32 parser. The request starts when the
 * stream is created; `header` resolves as soon as the header record has arrived, before any
 * frame is decoded on the service; each frame is parsed when the consumer asks for it, so a
 * slow consumer slows the transfer down (backpressure) instead of buffering the whole morph.
 */

import { type ErrorRecord, StreamError, TransportError } from "./errors.js";
import { F32Parser, NDJSONParser, type RecordParser, type StreamRecord } from "./parsers.js";
import type { Frame, IntersectionsSummary, MorphHeader, StreamFormat } from "./types.js";

const noop = (): void => {};

/** Opens the response; throws APIError / TransportError itself. */
export type Opener = (signal: AbortSignal) => Promise<Response>;

export class MorphStream<H extends MorphHeader = MorphHeader> implements AsyncIterableIterator<Frame> {
  /** Resolves with the header record (rejects like the request: APIError, TransportError, StreamError). */
  readonly header: Promise<H>;
  /** The transport in use. */
  readonly format: StreamFormat;
  /** Aborted when the stream is cancelled (by the caller's signal, `abort()`, or an early `break`). */
  readonly signal: AbortSignal;
  /** Frames handed out so far. */
  framesReceived = 0;
  /** True once the end record was read and checked. */
  completed = false;
  /** With `intersections: true`, once completed: the end record's summary. */
  intersections: IntersectionsSummary | undefined;

  private readonly controller = new AbortController();
  private readonly parser: RecordParser;
  private readonly started: Promise<void>;
  private readonly unlink: () => void;
  private reader: ReadableStreamDefaultReader<Uint8Array> | undefined;
  private records: StreamRecord[] = [];
  private head = 0;
  private bodyDone = false;
  private closed = false;
  private failure: unknown;
  private iterated = false;
  private chain: Promise<unknown> = Promise.resolve();
  private headerValue: H | undefined;

  constructor(open: Opener, format: StreamFormat, signal?: AbortSignal) {
    this.format = format;
    this.signal = this.controller.signal;
    this.parser = format === "f32" ? new F32Parser() : new NDJSONParser();
    if (signal !== undefined) {
      const forward = (): void => this.controller.abort(signal.reason);
      if (signal.aborted) forward();
      else signal.addEventListener("abort", forward, { once: true });
      this.unlink = () => signal.removeEventListener("abort", forward);
    } else {
      this.unlink = noop;
    }
    this.started = this.start(open);
    this.header = this.started.then(() => this.headerValue as H);
    // The caller may never look at one of these: do not report them as unhandled.
    this.started.catch(noop);
    this.header.catch(noop);
  }

  /** Cancel the request and the stream; a pending or later `next()` throws a TransportError with `aborted`. */
  abort(reason?: unknown): void {
    this.controller.abort(reason);
  }

  /** Read every frame (to the end record). */
  async collect(): Promise<{ header: H; frames: Frame[] }> {
    const frames: Frame[] = [];
    for await (const frame of this) frames.push(frame);
    return { header: await this.header, frames };
  }

  [Symbol.asyncIterator](): AsyncIterableIterator<Frame> {
    if (this.iterated) throw new TypeError("a MorphStream can be iterated once");
    this.iterated = true;
    return this;
  }

  next(): Promise<IteratorResult<Frame>> {
    const result = this.chain.then(() => this.step());
    this.chain = result.catch(noop);
    return result;
  }

  /** Stop early (a `break` out of `for await`): cancels the request, the service stops decoding. */
  async return(): Promise<IteratorResult<Frame>> {
    if (!this.closed) this.close(true);
    return { done: true, value: undefined };
  }

  private async start(open: Opener): Promise<void> {
    let response: Response;
    try {
      response = await open(this.signal);
    } catch (error) {
      this.fail(error);
      throw error;
    }
    if (response.body === null) {
      throw this.fail(new StreamError("truncated", "the response has no body", 0));
    }
    this.reader = response.body.getReader();
    while (this.headerValue === undefined) {
      const record = this.records[this.head];
      if (record !== undefined) {
        if (record.type !== "header") throw this.fail(new StreamError("protocol", "no header record", 0));
        this.head++;
        this.headerValue = record.header as H;
      } else if (this.bodyDone) {
        throw this.fail(new StreamError("truncated", "the stream ended before its header", 0));
      } else {
        await this.fill();
      }
    }
  }

  private async step(): Promise<IteratorResult<Frame>> {
    if (this.failure !== undefined) throw this.failure;
    if (this.closed) return { done: true, value: undefined };
    if (this.signal.aborted) {
      throw this.fail(new TransportError("the morph stream was aborted", true, this.signal.reason));
    }
    await this.started;
    for (;;) {
      const record = this.records[this.head];
      if (record !== undefined) {
        this.head++;
        if (this.head === this.records.length) {
          this.records = [];
          this.head = 0;
        }
        switch (record.type) {
          case "frame":
            this.framesReceived++;
            return { done: false, value: record.frame };
          case "end":
            if (record.frames !== this.framesReceived) {
              throw this.fail(new StreamError("protocol", `the end record counts ${record.frames} frames, `
                + `${this.framesReceived} arrived`, this.framesReceived));
            }
            this.completed = true;
            this.intersections = record.intersections;
            this.close(false);
            return { done: true, value: undefined };
          case "error":
            throw this.fail(errorRecordFailure(record.error, this.framesReceived));
          case "header":
            throw this.fail(new StreamError("protocol", "a second header record", this.framesReceived));
        }
      }
      if (this.bodyDone) {
        const header = this.headerValue;
        const expected = header === undefined ? "" : ` of ${header.frames}`;
        throw this.fail(new StreamError("truncated", `the stream ended without its end record after `
          + `${this.framesReceived}${expected} frames`, this.framesReceived));
      }
      await this.fill();
    }
  }

  /** Read one chunk into the parser (or note the end of the body). */
  private async fill(): Promise<void> {
    const reader = this.reader as ReadableStreamDefaultReader<Uint8Array>;
    let chunk: ReadableStreamReadResult<Uint8Array>;
    try {
      chunk = await reader.read();
    } catch (cause) {
      if (this.signal.aborted) {
        throw this.fail(new TransportError("the morph stream was aborted", true, this.signal.reason));
      }
      throw this.fail(new StreamError("truncated", `the connection broke after ${this.parser.frames} frames: `
        + `${describe(cause)}`, this.framesReceived, { cause }));
    }
    if (this.signal.aborted) {
      throw this.fail(new TransportError("the morph stream was aborted", true, this.signal.reason));
    }
    if (chunk.done) {
      this.bodyDone = true;
      this.parser.finish(this.records);
      return;
    }
    try {
      this.parser.push(chunk.value, this.records);
    } catch (error) {
      throw this.fail(error);
    }
  }

  /** Record the failure, release the connection, and hand the error back for throwing. */
  private fail(error: unknown): unknown {
    if (this.failure === undefined) this.failure = error;
    this.close(true);
    return this.failure;
  }

  private close(cancel: boolean): void {
    this.closed = true;
    this.unlink();
    const reader = this.reader;
    if (reader === undefined) {
      if (cancel && !this.signal.aborted) this.controller.abort(new DOMException("stream closed", "AbortError"));
      return;
    }
    if (cancel) {
      reader.cancel().catch(noop);
      if (!this.signal.aborted) this.controller.abort(new DOMException("stream closed", "AbortError"));
    } else {
      // Completed: drain the (empty) rest so the connection can be reused; cancel if anything follows.
      reader.read().then((rest) => (rest.done ? undefined : reader.cancel()), noop).catch(noop);
    }
  }
}

function errorRecordFailure(record: ErrorRecord, frames: number): StreamError {
  return new StreamError("error-record", `the morph failed after ${frames} frames: ${record.status} `
    + `${record.title}: ${record.detail}`, frames, { record });
}

function describe(error: unknown): string {
  if (error instanceof Error) {
    const cause = (error as { cause?: unknown }).cause;
    return cause instanceof Error ? `${error.message} (${cause.message})` : error.message;
  }
  return String(error);
}
