#!/usr/bin/python3
"""The documents state what is true now: no commit hashes or dates in README.md, docs/,
the case READMEs or lib/'s comments (history is git log; a measurement's commit and
machine live in its results JSON), and the README stays a front door (under 200 lines).

  /usr/bin/python3 tests/verify/test_docs.py -v
"""
import pathlib
import re
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATE = re.compile(r"\b20[0-9]{2}-[01][0-9]-[0-3][0-9]\b")
HEX = re.compile(r"\b[0-9a-f]{7,40}\b")


def commit_like(text):
    return [w for w in HEX.findall(text) if re.search(r"[a-f]", w) and re.search(r"[0-9]", w)]


def comments(source):
    """The text of // and /* */ comments of a C++ file (string literals skipped)."""
    out, i, n = [], 0, len(source)
    while i < n:
        c = source[i]
        if c == '"':
            i += 1
            while i < n and source[i] != '"':
                i += 2 if source[i] == "\\" else 1
        elif source.startswith("//", i):
            j = source.find("\n", i)
            out.append(source[i:j if j >= 0 else n])
            i = j if j >= 0 else n
        elif source.startswith("/*", i):
            j = source.find("*/", i)
            out.append(source[i:j if j >= 0 else n])
            i = j + 2 if j >= 0 else n
        i += 1
    return "\n".join(out)


class HistoryFree(unittest.TestCase):
    def prose(self):
        files = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), *sorted((ROOT / "cases").glob("*/README.md"))]
        return [(f, f.read_text()) for f in files]

    def code_comments(self):
        return [(f, comments(f.read_text())) for f in sorted((ROOT / "lib").rglob("*")) if f.suffix in (".h", ".cpp")]

    def test_no_dates_or_commit_hashes(self):
        for path, text in self.prose() + self.code_comments():
            with self.subTest(file=str(path.relative_to(ROOT))):
                self.assertEqual(DATE.findall(text), [], "dates belong in git log or a results JSON")
                self.assertEqual(commit_like(text), [], "commit hashes belong in git log or a results JSON")

    def test_the_readme_is_under_200_lines(self):
        self.assertLess(len((ROOT / "README.md").read_text().splitlines()), 200)


if __name__ == "__main__":
    unittest.main()
