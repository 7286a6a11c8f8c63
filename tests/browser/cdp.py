"""A minimal Chrome DevTools Protocol client over --remote-debugging-pipe.

Chromium reads the protocol's commands on its fd 3 and writes its replies and
events on fd 4, one JSON message each, terminated by a NUL byte. Standard
library only: no websocket, no port, nothing listens on the network.
"""

import ctypes
import fcntl
import json
import os
import select
import shutil
import signal
import subprocess
import tempfile
import time


class CdpError(RuntimeError):
    pass


def find_chromium():
    """The browser to run: $CHROMIUM, else Debian's chromium on PATH (None: not installed)."""
    env = os.environ.get("CHROMIUM")
    if env:
        return env if shutil.which(env) else None
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return None


class Browser:
    """One headless Chromium, a fresh profile, killed with its process group on close()."""

    def __init__(self, executable, log_path=None, width=1280, height=900):
        self._profile = tempfile.mkdtemp(prefix="tsm-browser-profile-")
        self._buffer = b""
        self._next_id = 0
        self._pending_events = []  # events read while waiting for a reply
        self._closed = False
        self.width, self.height = width, height
        to_child_r, self._to_child = os.pipe()
        self._from_child, from_child_w = os.pipe()

        def child_fds():
            # The browser dies with this process, even if it is killed (SIGKILL) before close().
            try:
                ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
            except (OSError, AttributeError):
                pass
            # Move both ends above the low numbers first: a pipe's own fd may be 3 or 4.
            a = fcntl.fcntl(to_child_r, fcntl.F_DUPFD, 10)
            b = fcntl.fcntl(from_child_w, fcntl.F_DUPFD, 10)
            os.dup2(a, 3)
            os.dup2(b, 4)

        args = [
            executable, "--headless=new", "--no-sandbox", "--disable-gpu",
            "--remote-debugging-pipe", "--user-data-dir=" + self._profile,
            "--no-first-run", "--no-default-browser-check", "--disable-extensions",
            "--disable-background-networking", "--disable-sync", "--disable-component-update",
            "--disable-default-apps", "--mute-audio", "--hide-scrollbars",
            "--force-device-scale-factor=1", "--window-size=%d,%d" % (width, height),
            "about:blank",
        ]
        self._log = open(log_path or os.devnull, "wb")
        self.process = subprocess.Popen(
            args, stdin=subprocess.DEVNULL, stdout=self._log, stderr=self._log,
            pass_fds=(3, 4), preexec_fn=child_fds, start_new_session=True)
        os.close(to_child_r)
        os.close(from_child_w)

    # --- transport -------------------------------------------------------
    def _write(self, message):
        data = json.dumps(message).encode() + b"\0"
        while data:
            n = os.write(self._to_child, data)
            data = data[n:]

    def _read(self, deadline):
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError("no message from the browser in time")
            ready, _, _ = select.select([self._from_child], [], [], left)
            if not ready:
                continue
            chunk = os.read(self._from_child, 1 << 20)
            if not chunk:
                raise CdpError("the browser closed its pipe (exit code %s)" % self.process.poll())
            self._buffer += chunk
        message, _, self._buffer = self._buffer.partition(b"\0")
        return json.loads(message)

    def send(self, method, params=None, session=None, timeout=20.0):
        """Sends a command and returns its result; events read meanwhile are kept for events()."""
        self._next_id += 1
        mid = self._next_id
        message = {"id": mid, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        self._write(message)
        deadline = time.monotonic() + timeout
        while True:
            reply = self._read(deadline)
            if reply.get("id") == mid:
                if "error" in reply:
                    raise CdpError("%s: %s" % (method, reply["error"].get("message")))
                return reply.get("result", {})
            if "method" in reply:
                self._pending_events.append(reply)

    def events(self, timeout):
        """Yields the events kept and then those that arrive until timeout (seconds) has passed."""
        deadline = time.monotonic() + timeout
        while True:
            while self._pending_events:
                yield self._pending_events.pop(0)
            try:
                message = self._read(deadline)
            except TimeoutError:
                return
            if "method" in message:
                yield message

    # --- lifetime --------------------------------------------------------
    def close(self):
        if self._closed:
            return
        self._closed = True
        if self.process.poll() is None:
            try:
                self._write({"id": 0, "method": "Browser.close", "params": {}})
                self.process.wait(timeout=5)
            except (OSError, subprocess.TimeoutExpired):
                pass
        if self.process.poll() is None:
            try:
                os.killpg(self.process.pid, signal.SIGKILL)  # its own group (start_new_session)
            except ProcessLookupError:
                pass
            self.process.wait(timeout=5)
        else:
            try:  # helpers (zygote, renderers) that outlived the browser process
                os.killpg(self.process.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        for fd in (self._to_child, self._from_child):
            try:
                os.close(fd)
            except OSError:
                pass
        self._log.close()
        shutil.rmtree(self._profile, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
