#!/usr/bin/env python3
"""A line-oriented TCP proxy on 127.0.0.1 that injects faults between `accelcal run` and an
instrument: it drops, cuts or rewrites chosen lines in either direction.

Each rule names a direction (to the instrument or from it), a regular expression matched against
the whole line, and which occurrence counts (1 = the first matching line, over every connection;
"2+" = the second and every one after it):

  --drop    DIR PATTERN N            the line is not passed on
  --cut     DIR PATTERN N            the line is not passed on and the connection is closed
  --stall   DIR PATTERN N MS         the line is passed on after MS milliseconds
  --rewrite DIR PATTERN N TEXT       the line is replaced by TEXT: {line} stands for the line,
                                     {repeat:K:X} for X written K times, \\xNN for a raw byte

DIR is `up` (client to instrument) or `down` (instrument to client). With --raw the bytes pass
unchanged and no rule applies (a stand-in for a server that can be stopped: kill the proxy). The proxy prints
"proxy on 127.0.0.1:PORT" once it listens, stops after --duration-s, and sends traffic to the
--target on 127.0.0.1 only.
"""
import argparse
import re
import socket
import sys
import threading
import time


class Rule:
    def __init__(self, action, direction, pattern, nth, text=None):
        if direction not in ("up", "down"):
            raise SystemExit(f"line_proxy: direction must be up or down, got {direction!r}")
        self.action = action
        self.direction = direction
        self.pattern = re.compile(pattern.encode())
        self.every = nth.endswith("+")
        self.nth = int(nth.rstrip("+"))
        self.text = text
        self.seen = 0
        self.fired = False

    def replacement(self, line):
        text = re.sub(r"\{repeat:(\d+):([^}]*)\}", lambda m: m.group(2) * int(m.group(1)),
                      self.text)
        raw = text.encode("latin-1").decode("unicode_escape").encode("latin-1")
        return raw.replace(b"{line}", line)


class Proxy:
    def __init__(self, target_port, rules, log, raw=False):
        self.raw = raw
        self.target_port = target_port
        self.rules = rules
        self.lock = threading.Lock()
        self.log = log

    def decide(self, direction, line):
        """Returns (what to send or None, whether to close the connection)."""
        with self.lock:
            for r in self.rules:
                if r.fired or r.direction != direction or not r.pattern.fullmatch(line):
                    continue
                r.seen += 1
                if r.seen < r.nth or (r.seen > r.nth and not r.every):
                    continue
                r.fired = not r.every
                shown = line[:60].decode("latin-1")
                self.log.write(f"line_proxy: {r.action} {direction} {shown!r}\n")
                self.log.flush()
                if r.action == "drop":
                    return None, False
                if r.action == "cut":
                    return None, True
                if r.action == "stall":
                    return ("stall", int(r.text) / 1000.0), False
                return r.replacement(line), False
        return line, False

    def pump(self, src, dst, direction, closed):
        buffer = b""
        try:
            while not closed.is_set():
                chunk = src.recv(65536)
                if not chunk:
                    break
                if self.raw:
                    dst.sendall(chunk)
                    continue
                buffer += chunk
                while b"\n" in buffer:
                    line, buffer = buffer.split(b"\n", 1)
                    out, cut = self.decide(direction, line.rstrip(b"\r"))
                    if cut:
                        return
                    if isinstance(out, tuple):  # a stall: the line goes on later
                        time.sleep(out[1])
                        out = line
                    if out is not None:
                        dst.sendall(out + b"\n")
        except OSError:
            pass
        finally:
            closed.set()
            for s in (src, dst):
                try:
                    s.shutdown(socket.SHUT_RDWR)
                except OSError:
                    pass

    def serve(self, client):
        try:
            upstream = socket.create_connection(("127.0.0.1", self.target_port), timeout=5)
        except OSError:
            client.close()
            return
        upstream.settimeout(None)
        closed = threading.Event()
        a = threading.Thread(target=self.pump, args=(client, upstream, "up", closed), daemon=True)
        b = threading.Thread(target=self.pump, args=(upstream, client, "down", closed), daemon=True)
        a.start()
        b.start()
        a.join()
        b.join()
        client.close()
        upstream.close()


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--listen", type=int, default=0, help="port on 127.0.0.1 (0: any free port)")
    p.add_argument("--target", type=int, required=True, help="the instrument's port on 127.0.0.1")
    p.add_argument("--duration-s", type=float, default=60.0)
    p.add_argument("--raw", action="store_true", help="pass bytes unchanged (no rules)")
    p.add_argument("--drop", nargs=3, action="append", default=[], metavar=("DIR", "RE", "N"))
    p.add_argument("--cut", nargs=3, action="append", default=[], metavar=("DIR", "RE", "N"))
    p.add_argument("--stall", nargs=4, action="append", default=[],
                   metavar=("DIR", "RE", "N", "MS"))
    p.add_argument("--rewrite", nargs=4, action="append", default=[],
                   metavar=("DIR", "RE", "N", "TEXT"))
    a = p.parse_args()
    rules = ([Rule("drop", *r) for r in a.drop] + [Rule("cut", *r) for r in a.cut] +
             [Rule("rewrite", *r) for r in a.rewrite] + [Rule("stall", *r) for r in a.stall])
    listener = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    listener.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    listener.bind(("127.0.0.1", a.listen))
    listener.listen(8)
    listener.settimeout(0.1)
    print(f"proxy on 127.0.0.1:{listener.getsockname()[1]}", flush=True)
    proxy = Proxy(a.target, rules, sys.stdout, a.raw)
    until = time.monotonic() + a.duration_s
    while time.monotonic() < until:
        try:
            client, _ = listener.accept()
        except socket.timeout:
            continue
        threading.Thread(target=proxy.serve, args=(client,), daemon=True).start()
    listener.close()


if __name__ == "__main__":
    main()
