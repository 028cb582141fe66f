"""The key tables of docs/*.md are the registered schemas' own (taxi_sim.docgen)."""

from __future__ import annotations

from pathlib import Path

import pytest

from taxi_sim import docgen

DOCS = Path(__file__).resolve().parents[2] / "docs"
REGISTRY = docgen.registry()
DOC_FILES = sorted(DOCS.glob("*.md"))
REGIONS = [(f, name, table) for f in DOC_FILES for name, table in docgen.regions(f.read_text(encoding="utf-8"))]


def test_the_modules_that_declare_schemas_register_them():
    for name in ("scenario", "scenario.output", "scenario.solver", "tire"):
        assert name in REGISTRY, name
    assert any(n.startswith("aircraft") for n in REGISTRY) and any(n.startswith("runway") for n in REGISTRY)


@pytest.mark.parametrize("doc, name, table", REGIONS, ids=[f"{f.name}:{n}" for f, n, _ in REGIONS])
def test_each_doc_table_is_its_schemas_markdown(doc, name, table):
    assert name in REGISTRY, f"{doc.name} has a table for {name!r}, which no module registers"
    assert table == REGISTRY[name].markdown(), (f"{doc.name}: the {name} table differs from its schema; run "
                                                "python -m taxi_sim.docgen")


@pytest.mark.parametrize("name", ["scenario", "scenario.output", "scenario.solver", "tire"])
def test_robusts_schemas_each_have_a_doc_table(name):
    assert any(n == name for _, n, _ in REGIONS), f"no docs/*.md region for {name}"


def test_check_mode_finds_a_table_that_drifted(tmp_path):
    doc = tmp_path / "drifted.md"
    good = docgen.render("x\n<!-- schema:tire -->\n<!-- /schema -->\ny\n", REGISTRY)
    doc.write_text(good.replace("R0, unloaded outside radius", "R0, the radius"), encoding="utf-8")
    assert docgen.main(["--check", str(doc)]) == 1
    assert docgen.main([str(doc)]) == 0 and doc.read_text(encoding="utf-8") == good
    assert docgen.main(["--check", str(doc)]) == 0


def test_an_unregistered_schema_name_is_an_error():
    with pytest.raises(KeyError, match="no schema 'no-such'"):
        docgen.render("<!-- schema:no-such -->\n<!-- /schema -->\n", REGISTRY)
