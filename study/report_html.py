"""report.md as one self-contained HTML page: the Markdown the study's report uses
(headings, paragraphs, lists, tables, images, `code`, **bold**, *emphasis*) turned into
HTML, every image inline as a base64 data URI, so the page opens anywhere on its own.
`plots.py html REPORT.md OUT.html`; a missing image is an error, not a broken page."""
import base64
import html
import os
import re

STYLE = """body { font-family: sans-serif; max-width: 1050px; margin: 2em auto; padding: 0 1em; line-height: 1.45; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.92em; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
th { background: #eee; } img { max-width: 100%; } code { background: #f3f3f3; padding: 0 0.2em; }"""

IMAGE = re.compile(r"^!\[([^\]]*)\]\(([^)]+)\)$")


def inline(text):
    text = html.escape(text, quote=False)
    text = re.sub(r"`([^`]+)`", r"<code>\1</code>", text)
    text = re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", text)
    return re.sub(r"(?<![\w*])\*([^*\s][^*]*)\*(?![\w*])", r"<em>\1</em>", text)


def data_uri(path):
    with open(path, "rb") as f:
        return "data:image/png;base64," + base64.b64encode(f.read()).decode("ascii")


def cells(line):
    return [c.strip() for c in line.strip().strip("|").split("|")]


def table(lines):
    head, body = cells(lines[0]), [cells(line) for line in lines[2:]]
    out = "<table>\n<tr>" + "".join(f"<th>{inline(c)}</th>" for c in head) + "</tr>\n"
    for row in body:
        out += "<tr>" + "".join(f"<td>{inline(c)}</td>" for c in row) + "</tr>\n"
    return out + "</table>\n"


def block(lines, folder):
    first = lines[0]
    if first.startswith("#"):
        level = len(first) - len(first.lstrip("#"))
        return f"<h{level}>{inline(first[level:].strip())}</h{level}>\n"
    image = IMAGE.match(first.strip())
    if image and len(lines) == 1:
        alt, name = image.groups()
        return f'<p><img alt="{html.escape(alt)}" src="{data_uri(os.path.join(folder, name))}"></p>\n'
    if first.startswith("|"):
        return table(lines)
    if first.startswith("- "):
        items, current = [], []
        for line in lines:
            if line.startswith("- ") and current:
                items.append(" ".join(current))
                current = []
            current.append(line[2:] if line.startswith("- ") else line.strip())
        items.append(" ".join(current))
        return "<ul>\n" + "".join(f"<li>{inline(i)}</li>\n" for i in items) + "</ul>\n"
    return f"<p>{inline(' '.join(line.strip() for line in lines))}</p>\n"


def blocks(text):
    """Runs of lines between blank lines; a heading or an image line is a block of its own."""
    current = []
    for line in text.splitlines():
        alone = line.startswith("#") or IMAGE.match(line.strip())
        if not line.strip() or alone:
            if current:
                yield current
            current = []
            if alone:
                yield [line]
            continue
        current.append(line)
    if current:
        yield current


def convert(report_md, out_html):
    with open(report_md, encoding="utf-8") as f:
        text = f.read()
    folder = os.path.dirname(os.path.abspath(report_md))
    body = "".join(block(lines, folder) for lines in blocks(text))
    title = text.splitlines()[0].lstrip("# ") if text else "klopfdog study report"
    page = (f'<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n<title>{html.escape(title)}</title>\n'
            f"<style>\n{STYLE}\n</style>\n</head>\n<body>\n{body}</body>\n</html>\n")
    with open(out_html, "w", encoding="utf-8") as f:
        f.write(page)
