"""The package's import graph: arrows point one way down the data flow (scene -> atlas -> cameras -> render ->
texture -> sampling -> stages -> recipes -> cli), with no circle, not even through an import inside a function;
and every import inside a function says why it is there (an optional heavy package, or a context made on use)."""
import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1] / "roompainter"
PKG = "roompainter"


def _modules() -> dict[str, Path]:
    out = {}
    for p in sorted(ROOT.rglob("*.py")):
        rel = p.relative_to(ROOT.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = p
    return out


def _target(mod: str, is_pkg: bool, node: ast.ImportFrom | ast.Import, known: set[str]) -> list[str]:
    """The package modules an import statement in `mod` loads."""
    if isinstance(node, ast.Import):
        return [a.name for a in node.names if a.name.split(".")[0] == PKG and a.name in known]
    if node.level:
        base = mod.split(".") if is_pkg else mod.split(".")[:-1]
        base = base[: len(base) - (node.level - 1)]
        name = ".".join(base + ([node.module] if node.module else []))
    else:
        name = node.module or ""
    if name.split(".")[0] != PKG:
        return []
    out = [name] if name in known else []
    out += [f"{name}.{a.name}" for a in node.names if f"{name}.{a.name}" in known]
    return out


def import_graph() -> tuple[dict[str, set[str]], list[tuple[str, int, str]]]:
    """(module -> the package modules it imports, at any depth of its code; the function-level imports as
    (module, line, source line))."""
    mods = _modules()
    known = set(mods)
    graph: dict[str, set[str]] = {m: set() for m in mods}
    local = []
    for mod, path in mods.items():
        src = path.read_text()
        lines = src.splitlines()
        tree = ast.parse(src)
        is_pkg = path.name == "__init__.py"

        def walk(node, depth):
            for child in ast.iter_child_nodes(node):
                inner = depth + isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef))
                if isinstance(child, (ast.Import, ast.ImportFrom)):
                    graph[mod].update(t for t in _target(mod, is_pkg, child, known) if t != mod)
                    if depth:
                        local.append((mod, child.lineno, lines, child))
                walk(child, inner)
        walk(tree, 0)
    return graph, local


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(m):
        state[m] = 1
        stack.append(m)
        for n in sorted(graph[m]):
            if state.get(n) == 1:
                return stack[stack.index(n):] + [n]
            if n not in state:
                c = visit(n)
                if c:
                    return c
        stack.pop()
        state[m] = 2
        return None
    for m in sorted(graph):
        if m not in state:
            c = visit(m)
            if c:
                return c
    return None


def test_the_package_imports_no_circle():
    graph, _ = import_graph()
    cycle = _cycle(graph)
    assert cycle is None, "import circle: " + " -> ".join(cycle)


def test_the_graph_finds_a_circle():
    """The check itself: a circle through a function-level import is found."""
    assert _cycle({"a": {"b"}, "b": {"a"}}) == ["a", "b", "a"]
    graph, _ = import_graph()
    assert "roompainter.runs" in graph["roompainter.stages"]


def test_every_import_inside_a_function_says_why():
    """An import inside a function is for an optional or heavy package (or a context made on use): its own
    line, or the comment line above it (or above the group of imports it stands in), says which."""
    _, local = import_graph()
    bare = []
    for mod, line, lines, node in local:
        here, k = lines[line - 1], line - 2
        while k >= 0 and lines[k].strip().startswith(("from ", "import ")):     # a group of imports shares one
            k -= 1
        if "#" not in here and not (k >= 0 and lines[k].strip().startswith("#")):
            bare.append(f"{mod}:{line}: {here.strip()}")
    assert not bare, "imports inside functions without a reason:\n" + "\n".join(bare)
