"""Check the figures that README.md and doc/ quote against the code
(tests/quoted_figures.cmake; the manifest doc/quoted_figures.txt says the
format). For each manifest line: the quoted text occurs exactly once in its
document (a document edited so that it lost the figure fails, naming the
line), and the figure in it agrees with its value to the digits the text
shows, or within the line's tolerance or bound. The value is that of the
"key = value" lines of doc/cases/regenerate.sh (--figures) for the short
and output lines; the recorded value of the manifest for the reference
lines, and for the long and timing lines unless --long gives the keys of
a LONG run (then the recorded date must still be shown by the document
next to the figure: in its paragraph or list item, or for a table in the
paragraph that introduces it). Every failure names the document, the
quoted text, the figure, the value, and the manifest line.
Usage: python3 check_quoted_figures.py --figures FILE [--long FILE]
         [--docs ROOT] [--manifest FILE]
ROOT (default: the repository of this script) holds the documents."""
import argparse
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser()
parser.add_argument("--figures", required=True)
parser.add_argument("--long")
parser.add_argument("--docs", default=os.path.dirname(here))
parser.add_argument("--manifest")
args = parser.parse_args()
manifest = args.manifest or os.path.join(args.docs, "doc", "quoted_figures.txt")

NUMBER = (r"[-\u2212]?\d[\d ]*(?:\.\d+)?(?:[eE][-+]?\d+)?"
          r"|half|one|two|three|four|five|six|seven|eight|nine|ten")
KINDS = ("short", "output", "long", "timing", "reference")
WORDS = {"half": 0.5, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5,
         "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10}


def read_keys(path):
    keys = {}
    with open(path) as f:
        for line in f:
            if " = " in line:
                key, value = line.split(" = ", 1)
                keys[key.strip()] = float(value)
    return keys


def normalise(text):
    return re.sub(r"\s+", " ", text).strip()


def parse_figure(text):
    """The number in the text of a manifest line's brackets, and the size of
    half a unit of its last digit (0 for a word)."""
    t = text.replace("\u2212", "-").replace(" ", "").replace("\u2009", "")
    if t.lower() in WORDS:
        return float(WORDS[t.lower()]), 0.0
    m = re.fullmatch(r"-?(\d+)(?:\.(\d+))?(?:[eE]([-+]?\d+))?", t)
    if not m:
        raise ValueError("'%s' is not a number" % text)
    decimals = len(m.group(2) or "")
    exponent = int(m.group(3) or 0)
    return float(t), 0.5 * 10.0 ** (exponent - decimals)


def agrees(compare, figure, half_unit, value):
    """(agrees, what was asked)."""
    if compare == "digits":
        tol = half_unit * (1 + 1e-9) + 1e-12 * abs(figure)
        return abs(value - figure) <= tol, "|value - %g| <= %g" % (figure, half_unit)
    if compare.startswith("rel="):
        rel = float(compare[4:])
        return abs(value - figure) <= rel * abs(figure), \
            "|value - %g| <= %g x %g" % (figure, rel, figure)
    if compare == "max":
        return value <= figure, "value <= %g" % figure
    if compare == "min":
        return value >= figure, "value >= %g" % figure
    raise ValueError("unknown comparison '%s'" % compare)


figures = read_keys(args.figures)
long_figures = read_keys(args.long) if args.long else {}
texts = {}
failed = checked = 0
counts = {k: 0 for k in KINDS}


def report(n, ok, doc, text, message):
    global failed
    line = "%s: '%s' (manifest line %d): %s" % (doc, text, n, message)
    print(("ok    " if ok else "FAIL  ") + line)
    failed += 0 if ok else 1


with open(manifest, encoding="utf-8") as f:
    manifest_lines = f.read().split("\n")
for n, line in enumerate(manifest_lines, start=1):
    if not line.strip() or line.lstrip().startswith("#"):
        continue
    fields = line.split(" | ", 6)
    if len(fields) != 7:
        report(n, False, "?", line[:60], "not 7 fields separated by ' | '")
        continue
    doc, kind, key, compare, recorded, source, quoted = [x.strip() for x in fields]
    checked += 1
    m = re.fullmatch(r"([^\[\]]*)\[([^\[\]]+)\]([^\[\]]*)", quoted)
    if kind not in KINDS or not m:
        report(n, False, doc, quoted,
               "kind '%s' not one of %s, or not one [figure] in the text" % (kind, KINDS))
        continue
    counts[kind] += 1
    text = normalise(m.group(1) + m.group(2) + m.group(3))
    if doc not in texts:
        try:
            with open(os.path.join(args.docs, doc), encoding="utf-8") as d:
                texts[doc] = normalise(d.read())
        except OSError as e:
            texts[doc] = None
            report(n, False, doc, text, "cannot read the document: %s" % e)
    if texts[doc] is None:
        continue
    # The text around the figure, with whatever number the document has
    # in the figure's place.
    prefix, suffix = normalise(m.group(1) + "x")[:-1], normalise("x" + m.group(3))[1:]
    pattern = re.escape(prefix) + "(" + NUMBER + ")" + re.escape(suffix)
    found = [x.group(1) for x in re.finditer(pattern, texts[doc])]
    if len(found) != 1:
        report(n, False, doc, text,
               "the text is not in the document (edited? the figure lost?)" if not found
               else "the text occurs %d times, not once" % len(found))
        continue
    shown = found[0]
    located = prefix + shown + suffix
    try:
        figure, half_unit = parse_figure(shown)
    except ValueError as e:
        report(n, False, doc, located, str(e))
        continue
    text = located
    if half_unit > parse_figure(m.group(2))[1]:
        report(n, False, doc, text, "shows %s, fewer digits than the manifest's %s"
               % (shown, m.group(2)))
        continue

    date = None
    if kind in ("short", "output"):
        if key not in figures:
            report(n, False, doc, text, "key '%s' not among the figures of %s (%s)"
                   % (key, args.figures, source))
            continue
        value, origin = figures[key], "the run (%s = %.10g)" % (key, figures[key])
    else:
        rm = re.fullmatch(r"([-+0-9.eE]+)(?:\s*@\s*(\d{4}-\d\d-\d\d))?", recorded)
        if not rm or (kind != "reference" and not rm.group(2)):
            report(n, False, doc, text, "recorded '%s' is not VALUE @ YYYY-MM-DD" % recorded)
            continue
        value, date = float(rm.group(1)), rm.group(2)
        origin = "recorded %s" % recorded
        if kind in ("long", "timing") and key in long_figures:
            value = long_figures[key]
            origin = "the LONG run (%s = %.10g; recorded %s)" % (key, value, recorded)
        elif kind == "timing":
            compare = "digits"  # the manifest's recorded value, as printed
    if date:
        # The paragraph or list item of the figure shows the date of its run.
        # A table counts with the paragraph that introduces it: a table
        # has no place for a date of its own.
        raw = open(os.path.join(args.docs, doc), encoding="utf-8").read()
        blocks = []
        for b in re.split(r"\n\s*\n|\n(?=\s*- )", raw):
            if blocks and b.lstrip().startswith("|"):
                blocks[-1] += " " + b
            else:
                blocks.append(b)
        blocks = [normalise(b) for b in blocks]
        if not any(text in b and date in b for b in blocks):
            report(n, False, doc, text, "the paragraph of the figure does not give "
                   "the date of its run, %s (%s)" % (date, source))
            continue
    try:
        ok, asked = agrees(compare, figure, half_unit, value)
    except ValueError as e:
        report(n, False, doc, text, str(e))
        continue
    report(n, ok, doc, text, "quotes %s, %s: %s" % (
        shown, origin, asked if ok else
        "does not hold (%s; source: %s)" % (asked, source)))

print("%d figures (%s), %d failed" % (
    checked, ", ".join("%d %s" % (counts[k], k) for k in KINDS), failed))
sys.exit(1 if failed or checked == 0 else 0)
