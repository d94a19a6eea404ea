"""The source fingerprint that makes code edits rerun the pipeline."""
from dascs_repro.provenance import source_fingerprint


def test_fingerprint_follows_every_python_file_and_only_those(tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "a.py").write_text("x = 1\n")
    (tmp_path / "sub" / "b.py").write_text("y = 2\n")
    first = source_fingerprint(tmp_path)
    assert source_fingerprint(tmp_path) == first  # deterministic
    (tmp_path / "notes.txt").write_text("not code")
    assert source_fingerprint(tmp_path) == first
    (tmp_path / "sub" / "b.py").write_text("y = 3\n")
    edited = source_fingerprint(tmp_path)
    assert edited != first
    (tmp_path / "sub" / "b.py").rename(tmp_path / "sub" / "c.py")
    assert source_fingerprint(tmp_path) not in (first, edited)
