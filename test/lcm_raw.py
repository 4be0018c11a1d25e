"""A minimal LCM publisher of raw bytes, written from LCM's UDP multicast
protocol rather than through LCM or hibre: what an attacker (or a broken
peer) on the bus would send. Small messages go in one datagram (LC02); larger
ones in fragments (LC03), as LCM does. It sends only to the multicast group of
$HIBRE_LCM_URL or hibre's default, with TTL 0, so nothing leaves this host
(and the tests run it inside a private network namespace)."""
import os
import re
import socket
import struct

DEFAULT_URL = "udpm://239.255.76.67:7667?ttl=0"
SHORT_MAGIC = 0x4C433032  # "LC02"
LONG_MAGIC = 0x4C433033   # "LC03"
SHORT_MAX = 1400          # LCM's largest unfragmented message
FRAGMENT_MAX = 1400       # payload bytes per fragment


class RawPublisher:
    def __init__(self, url=None):
        url = url or os.environ.get("HIBRE_LCM_URL") or DEFAULT_URL
        m = re.match(r"udpm://([0-9.]+):([0-9]+)", url)
        if not m:
            raise ValueError(f"not a udpm URL: {url}")
        self.group = (m.group(1), int(m.group(2)))
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
        self.sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 0)
        self.sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 1)
        self.seq = 0

    def publish(self, channel, data):
        ch = channel.encode() + b"\0"
        self.seq = (self.seq + 1) & 0xFFFFFFFF
        if len(ch) + len(data) + 8 <= SHORT_MAX:
            self.sock.sendto(struct.pack(">II", SHORT_MAGIC, self.seq) + ch + bytes(data), self.group)
            return
        chunks = [data[i:i + FRAGMENT_MAX] for i in range(0, len(data), FRAGMENT_MAX)]
        offset = 0
        for n, chunk in enumerate(chunks):
            header = struct.pack(">IIIIHH", LONG_MAGIC, self.seq, len(data), offset, n, len(chunks))
            self.sock.sendto(header + (ch if n == 0 else b"") + bytes(chunk), self.group)
            offset += len(chunk)

    def close(self):
        self.sock.close()
