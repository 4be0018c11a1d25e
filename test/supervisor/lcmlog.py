"""A small reader of LCM's log file format (what lcm-logger writes and
lcm.EventLog reads), independent of the supervisor's writer: each event is
a sync word 0xEDA1DA01, then eventnum (int64), timestamp (int64, us),
channel length (int32), data length (int32), the channel and the data, all
big-endian."""
import struct

SYNC = 0xEDA1DA01
_HEAD = struct.Struct(">IqqII")


class Event:
    __slots__ = ("eventnum", "timestamp", "channel", "data")

    def __init__(self, eventnum, timestamp, channel, data):
        self.eventnum, self.timestamp, self.channel, self.data = eventnum, timestamp, channel, data


def read_events(path):
    """Every event of the log, in order. Raises ValueError on a torn or
    corrupt file (a bad sync word, a truncated event)."""
    events = []
    with open(path, "rb") as f:
        blob = f.read()
    pos = 0
    while pos < len(blob):
        if len(blob) - pos < _HEAD.size:
            raise ValueError(f"truncated event header at byte {pos}")
        sync, num, stamp, clen, dlen = _HEAD.unpack_from(blob, pos)
        if sync != SYNC:
            raise ValueError(f"bad sync word {sync:#x} at byte {pos}")
        pos += _HEAD.size
        if len(blob) - pos < clen + dlen:
            raise ValueError(f"truncated event {num} at byte {pos}")
        channel = blob[pos:pos + clen].decode()
        pos += clen
        events.append(Event(num, stamp, channel, blob[pos:pos + dlen]))
        pos += dlen
    return events


def fingerprint(data):
    return struct.unpack_from(">q", data, 0)[0]


def poster_sequence(data):
    """header.sequence of a poster (a message whose first member is a
    hibre.poster_header_t: its int64 sequence comes right after the
    fingerprint)."""
    return struct.unpack_from(">q", data, 8)[0]


def lcm_string(data, pos):
    """An LCM string at pos (int32 length with the NUL, bytes, NUL) -> (str, next pos)."""
    n = struct.unpack_from(">i", data, pos)[0]
    return data[pos + 4:pos + 4 + n - 1].decode(), pos + 4 + n


def reply_header(data):
    """(client, request_id, status, exception) of a hibre.reply_t."""
    client, pos = lcm_string(data, 8)
    request_id, status = struct.unpack_from(">qb", data, pos)
    exception, _ = lcm_string(data, pos + 9)
    return client, request_id, status, exception


def request_header(data):
    """(client, request_id, service) of a hibre.request_t."""
    client, pos = lcm_string(data, 8)
    request_id = struct.unpack_from(">q", data, pos)[0]
    service, _ = lcm_string(data, pos + 8)
    return client, request_id, service
