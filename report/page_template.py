"""The report's page template and its named blocks, filled only when every placeholder matches a value.

README.template.md and BENCHMARKS.template.md are the pages; sections/*.md hold the blocks the
generator picks among, each headed by a line `<!-- block NAME -->`. The syntax is described at the
top of README.template.md, in an HTML comment that is not part of the page. Standard library only.
"""
import re
import string
import sys

BLOCK = re.compile(r"^<!-- block ([\w.]+) -->\n", re.M)
LEADING_COMMENT = re.compile(r"\A<!--.*?-->\n+", re.S)
COMMENT = re.compile(r"<!--.*?-->\n?", re.S)
PAGES = ("README", "BENCHMARKS")  # each NAME.template.md is written as NAME.md


def fail(message):
    sys.exit("write_readme.py: " + message)


def fill(text, values, where):
    """The text with its $placeholders replaced: every placeholder needs a value, every value a placeholder."""
    template = string.Template(text)
    if not template.is_valid():
        stray = re.search(r"\$(?![$_a-zA-Z{])", text).start()
        fail("%s: the $ in '%s' starts no placeholder (write $$ for a dollar sign)"
             % (where, text[max(0, stray - 30):stray + 10]))
    missing, unused = set(template.get_identifiers()) - set(values), set(values) - set(template.get_identifiers())
    if missing or unused:
        fail("%s: no value for the placeholders %s; no placeholder for the values %s"
             % (where, sorted(missing) or "(none)", sorted(unused) or "(none)"))
    return template.substitute(values)


def unwrap(text):
    """A block's paragraphs, each joined into one line, so that a block can be wrapped freely;
    table rows keep their own lines."""
    lines = []
    for line in text.strip("\n").split("\n"):
        if line and lines and lines[-1] and not line.startswith("|") and not lines[-1].startswith("|"):
            lines[-1] += " " + line
        else:
            lines.append(line)
    return "\n".join(lines)


class Templates:
    """The page and the blocks of one report folder. `names` are the blocks the generator can ask
    for: sections/ must hold exactly those, so a misnamed variant fails every run, not only the
    run that would pick it."""

    def __init__(self, folder, names):
        self.blocks = {}  # name -> (its unwrapped text, where it is written)
        for path in sorted((folder / "sections").glob("*.md")):
            parts = BLOCK.split(path.read_text())
            for name, body in zip(parts[1::2], parts[2::2]):
                if name.split(".")[0] != path.stem:
                    fail("sections/%s holds the block %s: its name must start with %s." % (path.name, name, path.stem))
                if name in self.blocks:
                    fail("sections/%s holds the block %s twice" % (path.name, name))
                self.blocks[name] = (unwrap(COMMENT.sub("", body)), "sections/%s, block %s" % (path.name, name))
        if set(self.blocks) != set(names):
            fail("sections/ lacks the blocks %s and has the blocks %s, which the generator never asks for" % (
                sorted(set(names) - set(self.blocks)) or "(none)", sorted(set(self.blocks) - set(names)) or "(none)"))
        self.page_texts = {name: LEADING_COMMENT.sub("", (folder / (name + ".template.md")).read_text(), count=1)
                           for name in PAGES}

    def block(self, name, /, **values):
        if name not in self.blocks:
            fail("the generator asks for the block %s, which sections/ does not hold" % name)
        text, where = self.blocks[name]
        return fill(text, values, where)

    def pages(self, values):
        """Each page filled with the values it names (a value may serve both pages): every
        placeholder needs a value, and every value a placeholder on one page or the other."""
        filled, named = {}, set()
        for name, text in self.page_texts.items():
            identifiers = set(string.Template(text).get_identifiers())
            named |= identifiers
            where = name + ".template.md"
            own = {key: value for key, value in values.items() if key in identifiers}
            # An empty block leaves no blank lines behind: a run of them is one paragraph break.
            filled[name] = re.sub(r"\n{3,}", "\n\n", fill(text, own, where))
        if set(values) - named:
            fail("no placeholder on any page for the values %s" % sorted(set(values) - named))
        return filled
