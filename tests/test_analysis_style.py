"""House style of app.analysis: frozen dataclasses with a docstring under every field."""

from __future__ import annotations

import ast
import dataclasses
from pathlib import Path

import app.analysis as analysis

PACKAGE = Path(analysis.__file__).parent


def _dataclass_nodes():
    for path in sorted(PACKAGE.glob("*.py")):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.ClassDef) and any(
                "dataclass" in ast.unparse(d) for d in node.decorator_list
            ):
                yield path.name, node


def test_every_dataclass_is_frozen_and_documents_its_fields():
    found = 0
    for name, node in _dataclass_nodes():
        found += 1
        assert any("frozen=True" in ast.unparse(d) for d in node.decorator_list), node.name
        assert ast.get_docstring(node), f"{name}:{node.name} has no docstring"
        body = node.body
        for i, stmt in enumerate(body):
            if isinstance(stmt, ast.AnnAssign):
                nxt = body[i + 1] if i + 1 < len(body) else None
                documented = (
                    isinstance(nxt, ast.Expr)
                    and isinstance(nxt.value, ast.Constant)
                    and isinstance(nxt.value.value, str)
                )
                assert documented, f"{name}:{node.name}.{ast.unparse(stmt.target)} undocumented"
    assert found >= 10


def test_public_api_is_exported():
    for name in analysis.__all__:
        assert hasattr(analysis, name), name
    for name in ("ThesisChi2", "StudyAnalysis", "PowerResult", "RecognitionTable"):
        assert dataclasses.is_dataclass(getattr(analysis, name))
