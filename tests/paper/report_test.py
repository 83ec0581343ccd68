"""The report (paper/report.tex) builds when no result was generated: every
figure and table is then a "not measured" box naming its file, and names
with underscores (quality_cpu, generator_tests.tex) must print as they are
rather than break LaTeX. Run by CTest with Debian's /usr/bin/python3:

    report_test.py REPO

Exits 77 (CTest's skip) when latexmk or pdflatex is not installed: the
PDF build is optional (./scripts/paper installs its TeX packages).
"""

import os
import re
import shutil
import subprocess
import sys
import tempfile
import zlib

SKIP = 77


def pdf_text_chunks(path):
    """The decompressed content streams of a PDF, concatenated: enough to
    find a word set in one font run, as a typewriter name is (no kerning)."""
    data = open(path, "rb").read()
    chunks = []
    for m in re.finditer(rb"stream\r?\n(.*?)endstream", data, re.S):
        try:
            chunks.append(zlib.decompress(m.group(1)))
        except zlib.error:
            pass  # images and fonts that are not Flate streams
    return b"\n".join(chunks)


# Tables that list every experiment with its size themselves.
ALL_EXPERIMENT_TABLES = {"experiments.tex", "skipped.tex"}


def tables_without_size(repo):
    """The generated tables of paper/sections whose caption does not say
    which experiment size produced them (\\tablesize): checked without TeX."""
    missing = []
    sections = os.path.join(repo, "paper", "sections")
    for name in sorted(os.listdir(sections)):
        text = open(os.path.join(sections, name), encoding="utf-8").read()
        for m in re.finditer(r"\\resulttable(?:fit)?\{([^}]*)\}(.*?)\\end\{table\}", text, re.S):
            if m.group(1) not in ALL_EXPERIMENT_TABLES and "\\tablesize{" not in m.group(2):
                missing.append(f"{name}: {m.group(1)}")
    return missing


def abstract_claims(repo):
    """What the abstract says of Table I's objects: it must not call them the
    paper's (three are stand-ins, named couch-standin-sofa etc. in
    bench/experiments/table1.json), and must say so."""
    text = open(os.path.join(repo, "paper", "report.tex"), encoding="utf-8").read()
    abstract = " ".join(text.split("\\begin{abstract}")[1].split("\\end{abstract}")[0].split())
    problems = []
    if "with its objects" in abstract:
        problems.append('the abstract says Table I is repeated "with its objects"')
    if "stand-in" not in abstract:
        problems.append("the abstract does not say that Table I uses stand-ins")
    return problems


def main():
    repo = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
    failures = [f"the caption of {t} does not state the experiment size (\\tablesize)" for t in tables_without_size(repo)]
    failures += abstract_claims(repo)
    if not (shutil.which("latexmk") and shutil.which("pdflatex")):
        for f in failures:
            print("FAIL:", f, file=sys.stderr)
        print("skipped: latexmk or pdflatex is not installed" if not failures else f"{len(failures)} failure(s)")
        return 1 if failures else SKIP
    with tempfile.TemporaryDirectory() as tmp:
        empty = os.path.join(tmp, "generated")  # what scripts/paper puts on TEXINPUTS, here holding nothing
        os.makedirs(empty)
        out = os.path.join(tmp, "latex")
        env = dict(os.environ, TEXINPUTS=f"{empty}//:")
        proc = subprocess.run(["latexmk", "-pdf", "-interaction=nonstopmode", "-halt-on-error", "-quiet",
                               f"-outdir={out}", "report.tex"], cwd=os.path.join(repo, "paper"), env=env,
                              capture_output=True, text=True, timeout=300)
        log_path = os.path.join(out, "report.log")
        log = open(log_path, encoding="latin-1").read() if os.path.isfile(log_path) else ""
        if proc.returncode != 0:
            errors = [l for l in log.splitlines() if l.startswith("!")]
            failures.append(f"latexmk exited {proc.returncode}: {errors[:3] or proc.stdout[-500:]}")
        for name in ("quality_cpu", "generator_tests.tex", "table1.tex"):
            if f"report: not generated: {name}\n" not in log:
                failures.append(f"the log does not list {name} as not generated")
        pdf = os.path.join(out, "report.pdf")
        if os.path.isfile(pdf):
            if b"(quality_cpu)" not in pdf_text_chunks(pdf):
                failures.append("the PDF does not print the missing figure's name quality_cpu")
        elif proc.returncode == 0:
            failures.append("no report.pdf")
    for f in failures:
        print("FAIL:", f, file=sys.stderr)
    print("ok" if not failures else f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
