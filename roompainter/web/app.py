"""`roompainter serve [--jobs]`: one FastAPI app for the viewer's pages and, with --jobs, the job API.

    app = make_app(runs=[Path("runs/sample")])                      # the viewer (web/server.py's routes)
    app = make_app(jobs=Jobs(JobSettings(Path("runs/jobs"))), token="s3cret")
    serve_app(app, "127.0.0.1", 8000)

The job API (see README "Paint from Blender"):
    POST   /api/jobs                  multipart: scene (GLB, glTF with embedded data, or a zip of OBJ + MTL +
                                      textures) and options (JSON: paint's flags) -> {"id", "status_url"}
    GET    /api/jobs                  every job's status; GET /api/jobs/<id>: one job's
    GET    /api/jobs/<id>/events      server-sent events of the job's status until it ends
    GET    /api/jobs/<id>/result.glb  the painted scene; /api/jobs/<id>/files/<path>: any file of its run folder
    DELETE /api/jobs/<id>             cancel (the run folder stays resumable); POST /api/jobs/<id>/resume
    /run/<id>/                        the viewer page of a job's run

A status: {"id", "state" (queued, running, done, failed, cancelled), "stage", "instances_done", "instances",
"step", "steps", "eta_s", "error", ...}. With a token, every request needs `Authorization: Bearer <token>` (or,
for a browser, `?token=` once, which sets a cookie); a wrong one is 401.
"""
from __future__ import annotations

import asyncio
import hmac
import html
import json
import socket
import sys
from pathlib import Path

import uvicorn
from fastapi import FastAPI, Request
from fastapi.responses import JSONResponse, Response, StreamingResponse
from starlette.concurrency import run_in_threadpool

from ..errors import RoomPainterError
from ..files import inside
from .jobs import JobNotFound, Jobs
from .server import HEADERS, Reply, file_reply, numbered, route
from .uploads import UploadRefused, receive

TOKEN_COOKIE = "roompainter_token"
# Seconds between two looks at a job for its event stream, and between two keep-alive comments.
EVENTS_POLL_S, EVENTS_KEEPALIVE_S = 0.5, 15.0


def _error(status: int, message: str) -> JSONResponse:
    return JSONResponse({"error": message}, status_code=status, headers=HEADERS)


def _send(r: Reply, head: bool = False) -> Response:
    body = r.file.read_bytes() if r.file is not None else r.body
    return Response(b"" if head else body, status_code=r.status, media_type=r.ctype,
                    headers={**HEADERS, **r.headers, **({"Content-Length": str(len(body))} if head else {})})


def make_app(runs: list[Path] = (), jobs: Jobs | None = None, token: str | None = None) -> FastAPI:
    """The app: the viewer's pages for `runs` (/run/<i>/) and, with `jobs`, the job API and its runs' pages
    (/run/<job id>/). `token`: the bearer token every request must carry (None: none)."""
    app = FastAPI(title="RoomPainter", docs_url=None, redoc_url=None, openapi_url=None)
    given = numbered(list(runs))

    def all_runs() -> dict[str, Path]:
        return {**given, **(jobs.runs() if jobs is not None else {})}

    @app.middleware("http")
    async def check_token(request: Request, call_next):
        if token is None:
            return await call_next(request)
        sent = request.headers.get("authorization", "")
        sent = sent[len("Bearer "):] if sent.startswith("Bearer ") else request.cookies.get(TOKEN_COOKIE, "")
        query = request.query_params.get("token") or ""

        def valid(t: str) -> bool:
            return bool(t) and hmac.compare_digest(t.encode(), token.encode())
        if not (valid(sent) or valid(query)):
            return _error(401, "a valid token is needed (Authorization: Bearer <token>)")
        response = await call_next(request)
        if valid(query):            # a browser that came with ?token= keeps it in a cookie for the page's requests
            response.set_cookie(TOKEN_COOKIE, query, httponly=True, samesite="strict")
        return response

    if jobs is not None:
        _job_routes(app, jobs)

    @app.api_route("/{rest:path}", methods=["GET", "HEAD"], include_in_schema=False)
    async def viewer(request: Request, rest: str):
        raw = request.scope.get("raw_path", request.url.path.encode()).decode("latin-1")
        query = request.scope.get("query_string", b"").decode("latin-1")
        try:
            if jobs is not None and raw in ("/", "/index.html"):
                r = Reply(200, (await run_in_threadpool(jobs_html, jobs, given)).encode(), "text/html; charset=utf-8")
            else:
                r = await run_in_threadpool(route, raw, query, all_runs())
        except Exception as e:  # noqa: BLE001 - one bad request or run must not take the server down
            r = Reply(500, f"error: {type(e).__name__}\n".encode())
        return _send(r, request.method == "HEAD")

    return app


def jobs_html(jobs: Jobs, given: dict[str, Path]) -> str:
    """The job server's index page: every job (newest first) with its state, where it stands, its prompt and its
    links (the viewer page once its run exists, the painted GLB once done), then the runs given on the command
    line."""
    rows = []
    for jid in reversed(jobs.ids()):
        try:
            st = jobs.status(jid)
        except RoomPainterError as e:      # one damaged job must not take the page down
            st = {"state": "unreadable", "message": str(e), "prompt": "", "error": ""}
        links = [f'<a href="{html.escape(u)}">{t}</a>' for u, t in ((st.get("view_url"), "view"),
                                                                   (st.get("result_url"), "result.glb")) if u]
        where = st.get("error") if st["state"] == "failed" else st.get("message", "")
        rows.append(f"<tr><td>{html.escape(jid)}</td><td>{html.escape(st['state'])}</td>"
                    f"<td>{html.escape(str(where or ''))}</td><td>{html.escape(str(st.get('prompt') or ''))}</td>"
                    f"<td>{' '.join(links)}</td></tr>")
    runs = "".join(f'<li><a href="/run/{html.escape(k)}/">{html.escape(p.name)}</a></li>' for k, p in given.items())
    return ("<!doctype html><html><head><meta charset='utf-8'><title>RoomPainter jobs</title>"
            "<meta http-equiv='refresh' content='5'>"
            "<link rel='icon' href='data:,'><link rel='stylesheet' href='/static/viewer.css'></head>"
            f"<body class='index'><h1>RoomPainter: {len(rows)} jobs</h1><table id='jobs'><tr><th>job</th>"
            f"<th>state</th><th>where it stands</th><th>prompt</th><th></th></tr>{''.join(rows)}</table>"
            + (f"<h2>Runs</h2><ul>{runs}</ul>" if runs else "") + "</body></html>")


def _job_routes(app: FastAPI, jobs: Jobs) -> None:
    s = jobs.settings

    @app.exception_handler(JobNotFound)
    async def not_found(request: Request, e: JobNotFound):
        return _error(404, str(e))

    @app.post("/api/jobs")
    async def create(request: Request):
        limit = int(s.max_upload_mb * 2**20)
        length = request.headers.get("content-length")
        if length is not None and length.isdigit() and int(length) > limit:   # refused before a byte is read
            return _error(413, f"the upload is larger than the server's limit of {s.max_upload_mb:g} MB "
                               f"(--max-upload-mb)")
        try:
            form = await receive(request.stream(), request.headers.get("content-type", ""), jobs.spool, limit)
            jid = await run_in_threadpool(jobs.create, form.scene, form.options)
        except UploadRefused as e:
            return _error(e.status, str(e))
        except RoomPainterError as e:
            return _error(400, str(e))
        return JSONResponse({"id": jid, "status_url": f"/api/jobs/{jid}"}, status_code=201, headers=HEADERS)

    @app.get("/api/jobs")
    async def list_jobs():
        return JSONResponse([jobs.status(j) for j in jobs.ids()], headers=HEADERS)

    @app.get("/api/jobs/{jid}")
    async def status(jid: str):
        return JSONResponse(jobs.status(jid), headers=HEADERS)

    @app.delete("/api/jobs/{jid}")
    async def cancel(jid: str):
        return JSONResponse(await run_in_threadpool(jobs.cancel, jid), headers=HEADERS)

    @app.post("/api/jobs/{jid}/resume")
    async def resume(jid: str):
        return JSONResponse(jobs.resume(jid), headers=HEADERS)

    @app.get("/api/jobs/{jid}/events")
    async def events(jid: str):
        jobs.folder(jid)                 # 404 before the stream starts

        async def stream():
            last, quiet = None, 0.0
            while True:
                st = jobs.status(jid)
                key = json.dumps({k: v for k, v in st.items() if k != "elapsed_s"}, sort_keys=True)
                if key != last:
                    yield f"event: status\ndata: {json.dumps(st)}\n\n"
                    last, quiet = key, 0.0
                elif quiet >= EVENTS_KEEPALIVE_S:
                    yield ": keep-alive\n\n"
                    quiet = 0.0
                if st["state"] in ("done", "failed", "cancelled"):
                    return
                await asyncio.sleep(EVENTS_POLL_S)
                quiet += EVENTS_POLL_S
        return StreamingResponse(stream(), media_type="text/event-stream",
                                 headers={**HEADERS, "X-Accel-Buffering": "no"})

    @app.get("/api/jobs/{jid}/result.glb")
    async def result(jid: str):
        p = jobs.result(jid)
        if p is None:
            return _error(404, f"job {jid}: no result yet (state {jobs.status(jid)['state']})")
        return _send(Reply(200, ctype="model/gltf-binary", file=p))

    @app.get("/api/jobs/{jid}/files/{rel:path}")
    async def files(jid: str, rel: str, request: Request):
        raw = request.scope.get("raw_path", b"").decode("latin-1").lower()
        p = None if any(x in raw for x in ("%2f", "%5c", "%00", "%2e")) else inside(jobs.run_folder(jid), rel)
        return _error(404, "not found") if p is None else _send(file_reply(p))


def serve_app(app: FastAPI, host: str, port: int, what: str, out=None, on_stop=None) -> None:
    """Serve `app` until interrupted, printing the URL once it listens (port 0: any free port)."""
    out = out or sys.stdout
    try:
        sock = socket.socket(socket.AF_INET6 if ":" in host else socket.AF_INET, socket.SOCK_STREAM)
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        sock.bind((host, port))
        sock.listen(128)        # from here a client's connection waits in the backlog until uvicorn serves it
    except OSError as e:
        raise RoomPainterError(f"cannot listen on {host}:{port} ({e.strerror or e})") from None
    shown = "localhost" if host in ("127.0.0.1", "0.0.0.0", "::") else host
    print(f"serving {what} at http://{shown}:{sock.getsockname()[1]}/ (Ctrl-C stops)", file=out, flush=True)
    server = uvicorn.Server(uvicorn.Config(app, log_level="warning", timeout_keep_alive=20,
                                           timeout_graceful_shutdown=5))
    try:
        server.run(sockets=[sock])
    finally:
        if on_stop is not None:
            on_stop()
        sock.close()
