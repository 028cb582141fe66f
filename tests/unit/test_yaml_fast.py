"""Input files read through libyaml's parser give what the pure-Python one gives: values, lines, errors."""

from pathlib import Path

import pytest
import yaml

from taxi_sim.errors import InputError
from taxi_sim.inputs import yamlio

ROOT = Path(__file__).resolve().parents[2]
FILES = sorted(p for d in ("aircraft", "runways", "scenarios", "tests/data") for p in (ROOT / d).rglob("*.yaml"))

pytestmark = pytest.mark.skipif(yamlio._FastLoader is None, reason="PyYAML without libyaml")


def lines(d):
    """Values with every mapping's and list's recorded lines."""
    if isinstance(d, dict):
        return d.lines, d.start_line, {k: lines(v) for k, v in d.items()}
    if isinstance(d, list):
        return d.lines, d.start_line, [lines(v) for v in d]
    return type(d).__name__, d


def test_every_shipped_file_loads_the_same_with_its_lines():
    assert len(FILES) > 30
    for f in FILES:
        text = f.read_text()
        fast = yamlio._FastLoader(text, str(f))
        slow = yamlio._Loader(text, str(f))
        a, b = fast.get_single_data(), slow.get_single_data()
        assert lines(a) == lines(b), f
        assert fast.duplicate == slow.duplicate


def test_load_yaml_uses_the_fast_parser(monkeypatch, tmp_path):
    f = tmp_path / "a.yaml"
    f.write_text("a: 1\nb: [1, 2]\n")
    made = []

    class Counted(yamlio._FastLoader):
        def __init__(self, *args):
            made.append(1)
            super().__init__(*args)

    monkeypatch.setattr(yamlio, "_FastLoader", Counted)
    s = yamlio.load_yaml(f)
    assert made == [1] and s.data == {"a": 1, "b": [1, 2]} and s.data.lines == {"a": 1, "b": 2}


@pytest.mark.parametrize("text", ["a: 1\n b: 2\n", "a: [1, 2\n", "a: 'open\n", "a: 1\na: 2\n", "- a\nb: 1\n",
                                  "a: *nowhere\n", "a: \x07\n", "[" * 70 + "]" * 70 + "\n"])
def test_errors_are_those_of_the_pure_python_reader(tmp_path, monkeypatch, text):
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    with pytest.raises(InputError) as fast:
        yamlio.load_yaml(f)
    monkeypatch.setattr(yamlio, "_FastLoader", None)
    with pytest.raises(InputError) as slow:
        yamlio.load_yaml(f)
    assert str(fast.value) == str(slow.value)
