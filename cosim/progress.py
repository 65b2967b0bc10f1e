"""Progress of a long command: a tqdm bar on a terminal, otherwise one line every few seconds.

    with Progress(total=1000, desc="roundabout", unit="step") as bar:
        for _ in range(1000):
            ...
            bar.update(1)

Off a terminal (a log file, CI, a pipe) a line `desc: 300/1000 step, 12 s elapsed, about 28 s left`
goes to the stream every `every_s` seconds and once at the end, so a long run never looks hung.
"""

from __future__ import annotations

import sys
import time
from typing import Optional, TextIO

LINE_EVERY_S = 5.0


def format_duration(seconds: float) -> str:
    s = int(round(max(0.0, seconds)))
    if s < 60:
        return f"{s} s"
    if s < 3600:
        return f"{s // 60} min {s % 60:02d} s"
    return f"{s // 3600} h {s // 60 % 60:02d} min"


class Progress:
    """`update(n)`, `close()`; a no-op when not enabled. `initial` counts work done before (resume)
    and is left out of the rate."""

    def __init__(self, total: int, desc: str, unit: str = "step", enabled: bool = True, initial: int = 0,
                 stream: Optional[TextIO] = None, every_s: Optional[float] = None, clock=time.monotonic):
        self.total, self.desc, self.unit = int(total), desc, unit
        self.enabled = enabled
        self.stream = stream if stream is not None else sys.stderr
        self.every_s = float(LINE_EVERY_S if every_s is None else every_s)
        self.done = self._initial = int(initial)
        self._clock = clock
        self._t0 = self._last = clock()
        self._bar = None
        self._closed = False
        self._postfix = ""
        self._printed: Optional[int] = None  # the count the last line showed
        if enabled and _is_tty(self.stream):
            from tqdm import tqdm

            self._bar = tqdm(total=total, initial=initial, desc=desc, unit=unit, file=self.stream, leave=False,
                             dynamic_ncols=True, smoothing=0.1)

    def update(self, n: int = 1) -> None:
        self.done += n
        if not self.enabled:
            return
        if self._bar is not None:
            self._bar.update(n)
            return
        now = self._clock()
        if now - self._last >= self.every_s:
            self._last = now
            self._line(now)

    def set_postfix(self, refresh: bool = False, **values) -> None:
        """Extra fields for the bar and the lines, e.g. failed=2 (tqdm's signature)."""
        self._postfix = ", ".join(f"{k} {v}" for k, v in values.items())
        if self._bar is not None:
            self._bar.set_postfix(refresh=refresh, **values)

    def write(self, text: str, file: Optional[TextIO] = None) -> None:
        """A message that does not break the bar."""
        if self._bar is not None:
            self._bar.write(text, file=file or self.stream)
        else:
            print(text, file=file or self.stream, flush=True)

    def line(self) -> str:
        """The status line as it would be printed now."""
        return self._format(self._clock())

    def _format(self, now: float) -> str:
        elapsed = now - self._t0
        text = f"{self.desc}: {self.done}/{self.total} {self.unit}, {format_duration(elapsed)} elapsed"
        new = self.done - self._initial
        if 0 < new and self.done < self.total:
            text += f", about {format_duration(elapsed / new * (self.total - self.done))} left"
        return f"{text} ({self._postfix})" if self._postfix else text

    def _line(self, now: float) -> None:
        self._printed = self.done
        print(self._format(now), file=self.stream, flush=True)

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        if self._bar is not None:
            self._bar.close()
        elif self.enabled and self._printed is not None and self._printed != self.done:
            self._line(self._clock())  # the final count, after lines were shown (never for no work)

    def __enter__(self) -> "Progress":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _is_tty(stream) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False
