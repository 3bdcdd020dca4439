"""Reading the events of an LCM log file.

With LCM's Python bindings installed (`pip install lcm`, the `lcm` extra of
this package) their reader `lcm.EventLog` is used; without them a reader of
the same file format built in here. Both give the same events; choose one with
reader="lcm" or reader="builtin" (default "auto": lcm when importable).

LCM log format (lcm/eventlog.c), per event, big endian:
  uint32 magic 0xEDA1DA01, int64 event number, int64 timestamp [us, wall],
  int32 channel length, int32 data length, channel bytes, data bytes.
"""

import os
import struct
from collections import namedtuple

MAGIC = 0xEDA1DA01
_HEADER = struct.Struct(">IqqII")

Event = namedtuple("Event", "eventnum timestamp channel data")


class LogError(Exception):
    """The file is missing or not an LCM log. The message starts with the path."""


def check_log_file(path):
    if not os.path.exists(path):
        raise LogError("%s: no such file" % path)
    if os.path.isdir(path):
        raise LogError("%s: is a directory, not an LCM log file" % path)
    with open(path, "rb") as f:
        head = f.read(4)
    if not head:
        raise LogError("%s: empty file, not an LCM log" % path)
    if len(head) < 4 or struct.unpack(">I", head)[0] != MAGIC:
        raise LogError("%s: not an LCM log file (no LCM event magic at the start)" % path)


def lcm_available():
    try:
        import lcm  # noqa: F401
    except ImportError:
        return False
    return hasattr(lcm, "EventLog")


class LogReader:
    """Iterates the complete events of a log. After the iteration,
    trailing_bytes is the size of a cut-off last event (0 for a complete log)
    and backend says which reader ran ("lcm" or "builtin")."""

    def __init__(self, path, reader="auto"):
        if reader not in ("auto", "lcm", "builtin"):
            raise ValueError("reader must be 'auto', 'lcm' or 'builtin', got %r" % (reader,))
        check_log_file(path)
        if reader == "lcm" and not lcm_available():
            raise ImportError("reader='lcm' needs LCM's Python bindings: pip install lcm")
        self.path = path
        self.backend = "lcm" if reader == "lcm" or (reader == "auto" and lcm_available()) else "builtin"
        self.trailing_bytes = 0

    def __iter__(self):
        return self._lcm() if self.backend == "lcm" else self._builtin()

    def _builtin(self):
        size = os.path.getsize(self.path)
        end = 0
        with open(self.path, "rb") as f:
            while True:
                head = f.read(_HEADER.size)
                if len(head) < _HEADER.size:
                    break
                magic, num, ts, chlen, datalen = _HEADER.unpack(head)
                if magic != MAGIC:
                    raise LogError("%s: bad event magic at byte %d (corrupt log)" % (self.path, end))
                channel = f.read(chlen)
                data = f.read(datalen)
                if len(channel) < chlen or len(data) < datalen:
                    break
                end = f.tell()
                yield Event(num, ts, channel.decode("utf-8", "replace"), data)
        self.trailing_bytes = size - end

    def _lcm(self):
        import lcm

        size = os.path.getsize(self.path)
        log = lcm.EventLog(self.path, "r")
        end = 0
        try:
            while True:
                ev = log.read_next_event()
                if ev is None:
                    break
                end = log.tell()
                yield Event(ev.eventnum, ev.timestamp, ev.channel, ev.data)
        finally:
            log.close()
        self.trailing_bytes = size - end
