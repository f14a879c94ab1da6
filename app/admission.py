"""Back-pressure: a bounded number of morphs at once per worker, and a bounded queue.

A morph request (``POST /v1/meshes/morph``, ``POST /v1/skeletons/morph``) or an encode
request (``POST /v1/meshes/encode``, ``POST /v1/skeletons/encode``) takes a slot of its
worker's `Admission` after its whole body has been read (within `body_timeout_seconds` and the
body budget, see `app.routes.bodies.read_body`: a slow client never holds a slot), and holds it for
the whole response: parsing and building the core morph, every decoded frame of a stream or of
a glTF document, until the last byte is sent, the stream fails or the client goes away.
`AdmissionMiddleware` releases the slot when the request's ASGI call returns, whatever ended it.

When every slot is taken the request waits in a FIFO queue of at most `morph_queue_size`
requests for at most `queue_timeout_seconds`; a slot freed by a finished request is handed to
the oldest waiter directly. Only when the queue is full, or the wait runs out, the answer is
503 problem+json with ``Retry-After`` (seconds, estimated from the recent hold times and, when every
slot is taken, from how long the running requests have held theirs: a slot held longer than the
recent average says the average is stale). Waiting
requests hold their body in memory, so the bodies queued at once are bounded too
(`max_queued_bytes`, 4 x `max_body_bytes`: beyond it a request is refused as if the queue were
full). A waiter whose client disconnects leaves the queue at once (and the
``shapespace_morph_queue_waiting`` gauge goes down); the request ends as a 499.

The per-request compute budget (frames x points over `max_work`) is the job layer's
(`shapespace.jobs.check_work`): refused with 422 before the morph is built.

Each slot has its own build thread (`Admission.build`): the morph is built there, and when the
request ends its last reference is dropped there too. This is not style: scipy's SuperLU
(the factorisation of the `lsq` method) tracks its memory per thread, and a factor freed on
another thread than the one that made it is never freed (scipy issue #15921); built in a
pool thread and freed on the event loop, every mesh morph leaked its factorisation (about
0.5 MB for a 1,500-vertex mesh, growing with the mesh).

Everything here runs on the worker's event loop (one per uvicorn worker), so plain counters
suffice; the admission state is per app, and so per worker process.
"""

from __future__ import annotations

import asyncio
import contextvars
import gc
import math
import sys
import time
import traceback
from collections import deque
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import Any, Protocol, TypeVar

import anyio
from starlette.requests import ClientDisconnect, Request
from starlette.types import ASGIApp, Receive, Scope, Send

from app.problems import Problem, field_error
from app.settings import Settings

SCOPE_KEY = "shapespace.admission"
RETRY_AFTER_MAX = 120
T = TypeVar("T")


class Observer(Protocol):
    """What the metrics want to know (app.observability.Metrics implements it)."""

    def admission_changed(self, running: int, waiting: int) -> None: ...

    def admission_waited(self, seconds: float) -> None: ...

    def admission_rejected(self, reason: str) -> None: ...


class Overloaded(Problem):
    """503: no slot within the queue's bounds."""

    def __init__(self, reason: str, detail: str, retry_after: int):
        super().__init__(503, "Service Unavailable", detail, slug="overloaded",
                         errors=[field_error(None, detail)], headers={"Retry-After": str(retry_after)})
        self.reason = reason


class _Waiter:
    __slots__ = ("event", "slot", "size")

    def __init__(self, size: int = 0) -> None:
        self.event = anyio.Event()
        self.slot: int | None = None  # set when a slot is handed over
        self.size = size  # body bytes it holds


class Ticket:
    """A held slot (`slot` indexes its build thread); `release` is idempotent."""

    __slots__ = ("_admission", "since", "slot", "released")

    def __init__(self, admission: Admission, slot: int):
        self._admission = admission
        self.since = time.monotonic()
        self.slot = slot
        self.released = False
        admission._held.add(self)

    def release(self) -> None:
        if not self.released:
            self.released = True
            self._admission._held.discard(self)
            self._admission._release(self.slot, time.monotonic() - self.since)


class RequestState:
    """Per request: the tickets it holds and what must be dropped on a build thread."""

    __slots__ = ("tickets", "kept")

    def __init__(self) -> None:
        self.tickets: list[Ticket] = []
        self.kept: list[tuple[ThreadPoolExecutor, list]] = []

    def close(self) -> None:
        """Give back the slots and drop the kept objects on the threads that built them."""
        for ticket in self.tickets:
            ticket.release()
        kept, self.kept = self.kept, []
        for executor, box in kept:
            try:
                executor.submit(_drop, box)
            except RuntimeError:  # the executor is shut down (interpreter exit)
                box.clear()


def _drop(box: list, patience: float = 1.0) -> None:
    """Drop the one object in `box`, here, once nothing else refers to it.

    When a request ends, other references to its job may linger a moment: a worker thread that
    decoded the last frame still holds that step's function (anyio reports the result to the
    event loop before it deletes the function), and a stream cut by its client leaves its
    generator's frame in the traceback of the CancelledError that ended it, a reference cycle
    that only the garbage collector frees, on whatever thread it happens to run. Whoever lets
    go last frees the job on their thread. So: wait until this box is the only holder,
    collecting the young generations here if a few milliseconds are not enough (that frees such
    a cycle), then everything, for at most `patience` s.
    """
    obj = box.pop()
    start = time.monotonic()
    schedule = [(0.005, 1), (0.05, 2)]  # (after s, collect generations up to): the cycle is young
    while sys.getrefcount(obj) > 2:  # `obj` and getrefcount's argument
        waited = time.monotonic() - start
        if waited > patience:
            break
        if schedule and waited > schedule[0][0]:
            gc.collect(schedule.pop(0)[1])
        else:
            time.sleep(0.001)
    del obj


def _call(fn: Callable[..., T], args: tuple) -> T:
    try:
        return fn(*args)
    except BaseException as exc:
        # The traceback's frames hold what the call built; free it here, not on the event loop.
        traceback.clear_frames(exc.__traceback__)
        raise


class Admission:
    """`slots` morphs at once, at most `queue_size` waiting, each for at most `timeout` s."""

    def __init__(self, slots: int, queue_size: int, timeout: float, observer: Observer | None = None,
                 max_queued_bytes: int | None = None):
        self.slots = slots
        self.queue_size = queue_size
        self.timeout = timeout
        self.observer = observer
        self.max_queued_bytes = max_queued_bytes
        self.queued_bytes = 0
        self.running = 0
        self._waiters: deque[_Waiter] = deque()
        self._free = list(range(slots))[::-1]
        self._threads: dict[int, ThreadPoolExecutor] = {}
        self._hold = 1.0  # moving average of the seconds a slot is held, for Retry-After
        self._held: set[Ticket] = set()  # the tickets out now

    @classmethod
    def from_settings(cls, settings: Settings, observer: Observer | None = None) -> Admission:
        return cls(settings.max_concurrent_morphs, settings.morph_queue_size, settings.queue_timeout_seconds,
                   observer, 4 * settings.max_body_bytes)

    @property
    def waiting(self) -> int:
        return len(self._waiters)

    def retry_after(self) -> int:
        """Seconds until a slot is likely free for one more request: the queue ahead, at the
        recent hold time per slot, or, when every slot is taken and even the latest taken has been
        held longer than that, at the time that one has been held (it is no shorter than that)."""
        hold = self._hold
        if len(self._held) >= self.slots:
            now = time.monotonic()
            hold = max(hold, min(now - ticket.since for ticket in self._held))
        estimate = hold * (self.waiting + 1) / self.slots
        return int(min(RETRY_AFTER_MAX, max(1, math.ceil(estimate))))

    def _changed(self) -> None:
        if self.observer is not None:
            self.observer.admission_changed(self.running, self.waiting)

    def _reject(self, reason: str, detail: str) -> Overloaded:
        if self.observer is not None:
            self.observer.admission_rejected(reason)
        return Overloaded(reason, detail, self.retry_after())

    async def acquire(self, size: int = 0, receive: Receive | None = None) -> Ticket:
        """A slot at once, or after waiting in the queue; `Overloaded` (503) otherwise.

        `size` is the body bytes the request holds while it waits; `receive` (the request's ASGI
        receive, its body already read) is watched while waiting: a client that disconnects
        leaves the queue (`ClientDisconnect`)."""
        if self.running < self.slots and not self._waiters:
            self.running += 1
            self._changed()
            return Ticket(self, self._free.pop())
        if len(self._waiters) >= self.queue_size:
            raise self._reject("queue_full", f"the service is busy: {self.running} morphs are running and "
                               f"{self.waiting} waiting, the most this worker queues (morph_queue_size); "
                               "retry after the time in Retry-After")
        if self.max_queued_bytes is not None and self.queued_bytes + size > self.max_queued_bytes:
            raise self._reject("queue_full", f"the service is busy: {self.waiting} waiting requests hold "
                               f"{self.queued_bytes:,} body bytes, and this one would pass the {self.max_queued_bytes:,} "
                               "a worker queues (4 x max_body_bytes); retry after the time in Retry-After")
        waiter = _Waiter(size)
        self._waiters.append(waiter)
        self.queued_bytes += size
        self._changed()
        start = time.monotonic()
        gone = False
        try:
            with anyio.move_on_after(self.timeout):
                async with anyio.create_task_group() as group:
                    if receive is not None:
                        async def watch() -> None:
                            nonlocal gone
                            while (await receive())["type"] != "http.disconnect":
                                pass
                            gone = True
                            group.cancel_scope.cancel()

                        group.start_soon(watch)
                    await waiter.event.wait()
                    group.cancel_scope.cancel()
        except BaseException:
            # Cancelled while waiting (the server is stopping): give back a slot handed over meanwhile.
            self._leave(waiter)
            raise
        if self.observer is not None:
            self.observer.admission_waited(time.monotonic() - start)
        if gone:
            self._leave(waiter)
            raise ClientDisconnect()
        self.queued_bytes -= waiter.size if waiter.slot is not None else 0
        if waiter.slot is None:
            self._leave(waiter)
            raise self._reject("timeout", f"the service is busy: no morph slot became free within "
                               f"{self.timeout:g} s (queue_timeout_seconds); retry after the time in Retry-After")
        return Ticket(self, waiter.slot)

    def _leave(self, waiter: _Waiter) -> None:
        """A waiter gives up: back goes a slot handed to it meanwhile, or its place in the queue."""
        if waiter.slot is not None:
            self.queued_bytes -= waiter.size
            waiter.size = 0
            slot, waiter.slot = waiter.slot, None
            self._release(slot, self._hold)
        elif waiter in self._waiters:
            self._waiters.remove(waiter)
            self.queued_bytes -= waiter.size
            waiter.size = 0
            self._changed()

    def _release(self, slot: int, held: float) -> None:
        self._hold = 0.8 * self._hold + 0.2 * held
        if self._waiters:
            # Hand the slot to the oldest waiter: `running` stays the same.
            waiter = self._waiters.popleft()
            waiter.slot = slot
            waiter.event.set()
        else:
            self.running -= 1
            self._free.append(slot)
        self._changed()

    def thread(self, slot: int) -> ThreadPoolExecutor:
        """The build thread of a slot (started on first use)."""
        executor = self._threads.get(slot)
        if executor is None:
            executor = self._threads[slot] = ThreadPoolExecutor(1, thread_name_prefix=f"shapespace-build-{slot}")
        return executor

    async def build(self, ticket: Ticket, request: Request, fn: Callable[..., T], *args: Any) -> T:
        """`fn(*args)` on the ticket's build thread; the result is kept until the request ends
        and then dropped on that thread (see the module doc)."""
        executor = self.thread(ticket.slot)
        context = contextvars.copy_context()  # the request id reaches the thread's log lines
        result = await asyncio.get_running_loop().run_in_executor(executor, context.run, _call, fn, args)
        state = request.scope.get(SCOPE_KEY)
        if state is not None:
            state.kept.append((executor, [result]))
        return result


class AdmissionMiddleware:
    """Gives every HTTP request a `RequestState` and closes it when the request ends.

    The ASGI call returns only after the whole response (a stream's last byte included) has
    been sent, the stream failed, or the client went away, so this is where a slot comes back.
    """

    def __init__(self, app: ASGIApp):
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        state = scope[SCOPE_KEY] = RequestState()
        try:
            await self.app(scope, receive, send)
        finally:
            state.close()


async def admit(request: Request, size: int = 0) -> Ticket:
    """Take a slot of this app's `Admission` for the request (released when the request ends),
    whose body (`size` bytes) has been read; a client that leaves while waiting is a
    `ClientDisconnect`."""
    ticket = await request.app.state.admission.acquire(size, request.receive)
    state = request.scope.get(SCOPE_KEY)
    if state is not None:
        state.tickets.append(ticket)
    return ticket
