"""`roompainter serve RUN_DIR [RUN_DIR...]`: the painted room in the browser, from the run folders alone.

    server = make_server([Path("runs/sample")], "127.0.0.1", 8000)
    server.serve_forever()

Pages and data, all read from the run folders on every request (a run still painting is followed live):
    /                         the index of the runs (a single run redirects to its page)
    /run/<i>/                 the viewer page of run i (static/viewer.html)
    /run/<i>/api/info         JSON: prompt, model (and what its weights are), metrics, instances, preview cameras,
                              reference images
    /run/<i>/api/status       JSON: painting progress (stage, instances done, ETA) read from the run folder
    /run/<i>/api/mask/<k>.png instance k's final texture with unpainted texels in magenta
    /run/<i>/files/<path>     a file of run i (its GLB, textures/, stage1/, previews/, reference/)
    /static/<path>            the page's scripts (three.js and the viewer)

Only files inside the given folders are served: a path with "..", an absolute path, a backslash, an encoded
slash or a NUL, and anything whose real path (symlinks resolved) leaves the folder, answers 404.
"""
from __future__ import annotations

import html
import io
import json
import mimetypes
import re
import sys
from dataclasses import dataclass, field
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import unquote, urlsplit

import numpy as np
from PIL import Image, UnidentifiedImageError

from .. import runs as run_files
from ..errors import RoomPainterError
from ..files import inside
from ..runs import RunFiles, is_run_folder, run_status

STATIC = Path(__file__).resolve().parent / "static"
MAGENTA = (255, 0, 255)
mimetypes.add_type("text/javascript", ".js")
mimetypes.add_type("model/gltf-binary", ".glb")
# Seconds an idle connection may hold its thread (a client that opens many and sends nothing).
SOCKET_TIMEOUT_S = 20


def find_runs(paths: list[Path]) -> list[Path]:
    """The run folders among `paths`: a run folder itself, or every run folder one level below a folder that
    is not one (a batch output folder). Raises ValueError naming a path with none."""
    runs: list[Path] = []
    for p in paths:
        p = Path(p)
        if not p.is_dir():
            raise ValueError(f"{p}: no such folder")
        if is_run_folder(p):
            runs.append(p.resolve())
            continue
        inner = sorted(d.resolve() for d in p.iterdir() if d.is_dir() and is_run_folder(d))
        if not inner:
            raise ValueError(f"{p}: not a run folder and holds no run folders")
        runs += inner
    return runs


def run_info(root: Path) -> dict:
    """What the page shows of a run (see the module docstring). A run whose files are damaged or of the wrong
    shape shows what can be read of it."""
    files = RunFiles(root, contained=True)
    try:
        cfg = files.config()
        prompt, model_cfg = cfg.prompt, cfg.model.name
    except RoomPainterError:
        prompt, model_cfg = "", ""
    metrics = files.metrics() or {}
    model = str(metrics.get("model", model_cfg))
    real = metrics.get("real_weights") if isinstance(metrics.get("real_weights"), bool) else None
    if real is False:
        note = (f"{model} model: a small model trained by RoomPainter on procedural rooms, not SDXL"
                if model in ("demo", "demo-fast") else f"{model} model: random weights, not a real painting")
    else:
        note = ""
    rows_in = metrics.get("instances") if isinstance(metrics.get("instances"), list) else []
    rows = {r.get("name"): r for r in rows_in if isinstance(r, dict)}
    st1 = {k: rel for k, _, rel in files.textures(run_files.STAGE1_TEXTURES)}
    # The PBR maps, where the run made them (the lit mode shows the GLB's materials, which hold them).
    maps = {name: {k: rel for k, _, rel in files.textures(folder)}
            for name, folder in zip(("albedo", "roughness", "metallic"), run_files.PBR_MAPS)}
    insts = []
    names = list(rows)
    for k, sl, rel in files.textures():
        row = rows.get(names[k]) if k < len(names) else None
        insts.append({"index": k, "name": str(row["name"]) if row else sl,
                      "category": str(row.get("category", "")) if row else "",
                      "kind": str(row.get("kind", "")) if row else "", "texture": rel,
                      "stage1_texture": st1.get(k), "mask": f"api/mask/{k}.png",
                      **{name: m.get(k) for name, m in maps.items()},
                      "edited": bool(row.get("edited")) if row else False})
    keys = ("consistency_rmse", "coverage_stage1", "coverage_final", "novel_view_unpainted", "nfe", "res", "steps",
            "seed", "device")
    shown = {k: metrics[k] for k in keys if isinstance(metrics.get(k), (int, float, str))}
    if isinstance(metrics.get("time_s"), dict):
        shown["time_s"] = metrics["time_s"].get("total")
    cams = files.cameras()
    sheets = {k: v for k, v in (("previews", run_files.PREVIEW_SHEET), ("stage 1", run_files.STAGE1_SHEET))
              if files.file(v)}
    previews = files.previews()
    edited = metrics.get("edited") if isinstance(metrics.get("edited"), list) else []
    return {"title": root.name, "prompt": prompt, "model": model, "real_weights": real, "note": note,
            "metrics": shown, "instances": insts, "cameras": cams, "previews": previews, "sheets": sheets,
            "start_view": _start_view(cams), "glb": run_files.GLB if files.file(run_files.GLB) else None,
            "edited": [str(e) for e in edited], "status": run_status(root), "references": files.references(),
            "pbr": any(i["roughness"] for i in insts)}


def _start_view(cams: list) -> int:
    """The preview the viewer opens on: the one that sees the most instances (export.preview_cameras records
    how many each sees), else the first."""
    seen = [c.get("instances_seen", 0) if isinstance(c.get("instances_seen", 0), int) else 0 for c in cams]
    return int(max(range(len(seen)), key=lambda i: (seen[i], -i))) if seen else 0


def mask_png(root: Path, k: int) -> bytes | None:
    """Instance k's final texture with its unpainted texels in magenta (PNG bytes), or None where the run's
    files cannot give it (missing, outside the run, not an image, of the wrong size)."""
    files = RunFiles(root, contained=True)
    tex = {i: rel for i, _, rel in files.textures()}
    if k not in tex:
        return None
    try:
        with Image.open(inside(root, tex[k])) as im:
            img = np.asarray(im.convert("RGB")).copy()
        side = img.shape[0]
        inst = [rel for rel in files.finished_instances()
                if Path(rel).name.startswith(f"{k:03d}_")]
        painted = None
        if inst:
            with np.load(inside(root, inst[0]), allow_pickle=False) as z:
                painted = z["painted"]
        elif inside(root, run_files.STAGE1_PAINTED) is not None:
            with np.load(inside(root, run_files.STAGE1_PAINTED), allow_pickle=False) as z:
                all_p = z["painted"]
            sizes = []
            for _, _, rel in files.textures():
                with Image.open(inside(root, rel)) as im:
                    sizes.append(im.size[1])
            off = int(sum(s * s for s in sizes[:k]))
            painted = all_p[off:off + side * side]
    except (OSError, ValueError, KeyError, TypeError, AttributeError, SyntaxError, UnidentifiedImageError,
            Image.DecompressionBombError):
        return None
    if painted is None or painted.size != side * side:
        return None
    img[~painted.reshape(side, side).astype(bool)] = MAGENTA
    buf = io.BytesIO()
    Image.fromarray(img).save(buf, format="PNG")
    return buf.getvalue()


def index_html(runs: dict[str, Path]) -> str:
    """The index page: one row per run, linked to /run/<key>/."""
    rows = []
    for key, r in runs.items():
        try:      # one damaged run must not take the whole index down
            files = RunFiles(r, contained=True)
            st, info = run_status(r)["message"], files.metrics() or {}
            try:
                prompt = files.config().prompt
            except RoomPainterError:
                prompt = ""
        except Exception as e:  # noqa: BLE001 - whatever is wrong with it, the page shows the others
            st, info, prompt = f"unreadable ({type(e).__name__})", {}, ""
        name = r.parent.name if r.name == "run" else r.name      # a job's run folder is named for its job
        rows.append(f'<tr><td><a href="/run/{html.escape(key)}/">{html.escape(name)}</a></td>'
                    f'<td>{html.escape(str(prompt))}</td>'
                    f'<td>{html.escape(str(info.get("model", "")))}</td>'
                    f'<td>{html.escape(st)}</td></tr>')
    heading = f"RoomPainter: {len(runs)} runs"
    return ("<!doctype html><html><head><meta charset='utf-8'><title>RoomPainter runs</title>"
            "<link rel='icon' href='data:,'><link rel='stylesheet' href='/static/viewer.css'></head>"
            "<body class='index'>"
            f"<h1>{html.escape(heading)}</h1><table id='runs'><tr><th>run</th><th>prompt</th><th>model</th>"
            f"<th>status</th></tr>{''.join(rows)}</table></body></html>")


@dataclass
class Reply:
    """One answer of the viewer's routes, whatever server sends it: a status, a body (or a file to send) and
    its type and extra headers."""

    status: int
    body: bytes = b""
    ctype: str = "text/plain; charset=utf-8"
    headers: dict = field(default_factory=dict)
    file: Path | None = None          # send this file's bytes as the body


NOT_FOUND = Reply(HTTPStatus.NOT_FOUND, b"not found\n")
# A run's key in its URL (/run/<key>/): its index among `roompainter serve`'s folders, or a job's id.
_RUN_URL = re.compile(r"^/run/([A-Za-z0-9_-]{1,64})(/.*)?$")


def file_reply(path: Path | None) -> Reply:
    if path is None:
        return NOT_FOUND
    return Reply(HTTPStatus.OK, ctype=mimetypes.guess_type(path.name)[0] or "application/octet-stream", file=path)


def _json_reply(obj) -> Reply:
    return Reply(HTTPStatus.OK, json.dumps(obj).encode(), "application/json")


def route(raw_path: str, query: str, runs: dict[str, Path]) -> Reply:
    """The viewer's answer to GET `raw_path` (as sent, still percent-encoded) with `query` (without its "?"),
    for the runs by key (see the module docstring). Used by the stdlib server here and by the FastAPI app
    (web/app.py), so both serve the same pages."""
    q = f"?{query}" if query else ""
    low = raw_path.lower()
    # Encoded slashes, backslashes and dots never name a file of a run: refuse before decoding.
    if any(x in low for x in ("%2f", "%5c", "%00", "%2e")) or "\\" in raw_path:
        return NOT_FOUND
    path = unquote(raw_path)
    if path in ("/", "/index.html"):
        if len(runs) == 1:     # the query (?view=N, ?ui=0) goes along
            return Reply(HTTPStatus.FOUND, headers={"Location": f"/run/{next(iter(runs))}/{q}"})
        return Reply(HTTPStatus.OK, index_html(runs).encode(), "text/html; charset=utf-8")
    if path.startswith("/static/"):
        return file_reply(inside(STATIC, path[len("/static/"):]))
    m = _RUN_URL.match(path)
    if not m or m.group(1) not in runs:
        return NOT_FOUND
    if m.group(2) is None:            # the page's relative URLs need the slash
        return Reply(HTTPStatus.FOUND, headers={"Location": f"/run/{m.group(1)}/{q}"})
    root, rest = runs[m.group(1)], m.group(2)
    if rest == "/":
        return file_reply(STATIC / "viewer.html")
    if rest == "/api/info":
        return _json_reply(run_info(root))
    if rest == "/api/status":
        return _json_reply(run_status(root))
    mm = re.match(r"^/api/mask/(\d{1,9})\.png$", rest)
    if mm:
        body = mask_png(root, int(mm.group(1)))
        return NOT_FOUND if body is None else Reply(HTTPStatus.OK, body, "image/png")
    if rest.startswith("/files/"):
        return file_reply(inside(root, rest[len("/files/"):]))
    return NOT_FOUND


def numbered(runs: list[Path]) -> dict[str, Path]:
    """`roompainter serve`'s runs by key: their index in the order given."""
    return {str(i): r for i, r in enumerate(runs)}


class Handler(BaseHTTPRequestHandler):
    runs: dict[str, Path] = {}
    server_version = "RoomPainter"
    timeout = SOCKET_TIMEOUT_S

    def log_message(self, fmt, *args):   # quiet: the terminal shows the URL, not every request
        pass

    def _send(self, r: Reply):
        body = r.file.read_bytes() if r.file is not None else r.body
        self.send_response(r.status)
        for k, v in {**HEADERS, "Content-Type": r.ctype, "Content-Length": str(len(body)), **r.headers}.items():
            self.send_header(k, v)
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(body)

    def do_HEAD(self):
        self.do_GET()

    def do_GET(self):
        try:
            url = urlsplit(self.path)
            self._send(route(url.path, url.query, self.runs))
        except (BrokenPipeError, ConnectionResetError):
            pass
        except Exception as e:  # noqa: BLE001 - one bad request or run must not take the server down
            self._send(Reply(HTTPStatus.INTERNAL_SERVER_ERROR, f"error: {type(e).__name__}\n".encode()))


# Every answer's headers besides its type and length: never cached (a run still painting changes), never sniffed.
HEADERS = {"Cache-Control": "no-store", "X-Content-Type-Options": "nosniff"}


def make_server(runs: list[Path], host: str = "127.0.0.1", port: int = 8000) -> ThreadingHTTPServer:
    """An HTTP server for these run folders (port 0: any free port; see server.server_address)."""
    handler = type("RunHandler", (Handler,), {"runs": numbered(list(runs))})
    srv = ThreadingHTTPServer((host, port), handler)
    srv.daemon_threads = True
    return srv


LOOPBACK = ("127.0.0.1", "localhost", "::1")


def check_bind(host: str, token: str | None) -> None:
    """Refuse a bind beyond this machine without a token (`roompainter serve --host`)."""
    if host not in LOOPBACK and not token:
        raise RoomPainterError(f"refusing to listen on {host} without --token: anyone who can reach this machine "
                               f"could use the server; give --token, or keep the default 127.0.0.1 and use an SSH "
                               f"tunnel")


def serve(paths: list[str], host: str = "127.0.0.1", port: int = 8000, out=None) -> None:
    """Serve until interrupted (on the standard library, without the server extra), printing the URL; this machine
    only (a token needs the server extra's app)."""
    out = out or sys.stdout
    try:
        runs = find_runs([Path(p) for p in paths])
    except ValueError as e:
        raise RoomPainterError(str(e)) from None
    try:
        srv = make_server(runs, host, port)
    except OSError as e:
        raise RoomPainterError(f"cannot listen on {host}:{port} ({e.strerror or e})") from None
    check_bind(host, None)
    shown = "localhost" if host in ("127.0.0.1", "0.0.0.0", "::") else host
    print(f"serving {len(runs)} run{'s' if len(runs) != 1 else ''} at http://{shown}:{srv.server_address[1]}/ "
          f"(Ctrl-C stops)", file=out, flush=True)
    try:
        srv.serve_forever(poll_interval=0.5)
    except KeyboardInterrupt:
        pass
    finally:
        srv.server_close()
