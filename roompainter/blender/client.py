"""A RoomPainter job server's client, on the standard library alone (Blender's Python has no requests).

    c = Client("http://127.0.0.1:8000", token="")
    job = c.submit(Path("scene.glb"), {"prompt": "A Japanese style kitchen", "model": "tiny"})
    c.status(job["id"]); c.download(f"/api/jobs/{job['id']}/result.glb", Path("painted.glb"))

Every failure is a ServerError with one line to show the user: the server's own message where it sent one.
"""
from __future__ import annotations

import json
import os
import urllib.error
import urllib.parse
import urllib.request
from pathlib import Path

TIMEOUT_S = 60.0


class ServerError(Exception):
    """One line for the user: what the server said, or why it could not be reached."""


class Client:
    def __init__(self, server: str, token: str = ""):
        server = (server or "").strip().rstrip("/")
        if not server.startswith(("http://", "https://")):
            raise ServerError(f"the server URL '{server}' must start with http:// or https://")
        self.server, self.token = server, (token or "").strip()

    def _request(self, method: str, path: str, body: bytes | None = None, ctype: str | None = None):
        req = urllib.request.Request(self.server + path, data=body, method=method)
        if ctype:
            req.add_header("Content-Type", ctype)
        if self.token:
            req.add_header("Authorization", f"Bearer {self.token}")
        try:
            return urllib.request.urlopen(req, timeout=TIMEOUT_S)
        except urllib.error.HTTPError as e:
            try:
                msg = json.loads(e.read().decode("utf-8")).get("error")
            except (ValueError, UnicodeDecodeError, AttributeError, OSError):
                msg = None
            raise ServerError(f"the server answered {e.code}: {msg or e.reason}") from None
        except (urllib.error.URLError, OSError) as e:
            reason = getattr(e, "reason", e)
            raise ServerError(f"cannot reach the RoomPainter server at {self.server} ({reason}); start it with "
                              f"`roompainter serve --jobs`") from None

    def _json(self, method: str, path: str, body: bytes | None = None, ctype: str | None = None):
        with self._request(method, path, body, ctype) as r:
            try:
                return json.loads(r.read().decode("utf-8"))
            except (ValueError, UnicodeDecodeError):
                raise ServerError(f"{self.server}{path}: the answer is not JSON (is this a RoomPainter "
                                  f"server?)") from None

    def submit(self, scene: Path, options: dict) -> dict:
        """POST the scene and options: {"id", "status_url"}."""
        boundary = "roompainter-" + os.urandom(12).hex()
        parts = [(f'--{boundary}\r\nContent-Disposition: form-data; name="options"\r\n'
                  f"Content-Type: application/json\r\n\r\n").encode() + json.dumps(options).encode() + b"\r\n",
                 (f'--{boundary}\r\nContent-Disposition: form-data; name="scene"; filename="{scene.name}"\r\n'
                  f"Content-Type: application/octet-stream\r\n\r\n").encode() + Path(scene).read_bytes() + b"\r\n",
                 f"--{boundary}--\r\n".encode()]
        return self._json("POST", "/api/jobs", b"".join(parts), f"multipart/form-data; boundary={boundary}")

    def status(self, jid: str) -> dict:
        return self._json("GET", f"/api/jobs/{urllib.parse.quote(jid)}")

    def cancel(self, jid: str) -> dict:
        return self._json("DELETE", f"/api/jobs/{urllib.parse.quote(jid)}")

    def download(self, path: str, dest: Path) -> Path:
        with self._request("GET", path) as r:
            Path(dest).write_bytes(r.read())
        return Path(dest)
