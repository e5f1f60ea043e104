"""Every picture that README.md and docs/*.md show is made by scripts/make_doc_images.sh, and the
script makes no picture they do not show (issue 20.5: docs that cannot go stale). A static check:
it reads the docs' image references and the script's --list, and does not regenerate anything
(the script itself takes about a minute and needs the real colon)."""
import glob
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tubemap_testing import check  # noqa: E402

root = os.environ.get("TUBEMAP_SOURCE_DIR") or os.path.abspath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
script = os.path.join(root, "scripts", "make_doc_images.sh")
# The script refuses a larger picture too; this keeps the committed ones within it.
MAX_BYTES = 500 * 1024

# Markdown images ![alt](path "title") and HTML <img src="path">; code spans such as `map.png`
# are file names in commands, not pictures.
MARKDOWN_IMAGE = re.compile(r"!\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
HTML_IMAGE = re.compile(r"<img\b[^>]*\bsrc\s*=\s*[\"']([^\"']+)[\"']", re.IGNORECASE)


def doc_images():
    """{repository-relative picture path: [the docs that show it]}."""
    found = {}
    docs = [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs", "*.md")))
    for doc in docs:
        with open(doc, encoding="utf-8") as f:
            text = f.read()
        for ref in MARKDOWN_IMAGE.findall(text) + HTML_IMAGE.findall(text):
            if re.match(r"[a-z]+://", ref):
                found.setdefault(ref, []).append(os.path.relpath(doc, root))
                continue
            path = os.path.relpath(os.path.normpath(os.path.join(os.path.dirname(doc), ref)), root)
            found.setdefault(path, []).append(os.path.relpath(doc, root))
    return found


shown = doc_images()
check(len(shown) >= 5, "the docs show %d pictures (README.md, docs/*.md): %s" % (len(shown), sorted(shown)))
remote = [p for p in shown if "://" in p]
check(not remote, "no picture is fetched from elsewhere (cannot be regenerated): %s" % remote)

listing = subprocess.run(["bash", script, "--list"], capture_output=True, text=True, timeout=60)
check(listing.returncode == 0, "make_doc_images.sh --list runs (exit %d, %s)"
      % (listing.returncode, listing.stderr.strip()))
made = [line.strip() for line in listing.stdout.splitlines() if line.strip()]
check(len(made) == len(set(made)), "the script lists each picture once: %s" % made)

not_made = sorted(set(shown) - set(made))
check(not not_made, "every picture the docs show is made by the script; not made: %s"
      % ["%s (in %s)" % (p, ", ".join(shown[p])) for p in not_made])
not_shown = sorted(set(made) - set(shown))
check(not not_shown, "the script makes no picture the docs do not show; extra: %s" % not_shown)

for path in made:
    full = os.path.join(root, path)
    check(os.path.isfile(full), "%s is in the repository" % path)
    size = os.path.getsize(full)
    check(size <= MAX_BYTES, "%s is %d KB (at most %d)" % (path, size // 1024, MAX_BYTES // 1024))
    with open(full, "rb") as f:
        check(f.read(8) == b"\x89PNG\r\n\x1a\n", "%s is a PNG" % path)

# Every step that the script's list names is a function the script defines (a renamed or
# deleted step would otherwise show only when the script is run).
with open(script, encoding="utf-8") as f:
    source = f.read()
entries = re.search(r"^IMAGES=\((.*?)^\)", source, re.S | re.M)
check(entries is not None, "the script declares its pictures in one IMAGES=( ... ) list")
steps = set(re.findall(r"\"\S+\s+(\w+)\"", entries.group(1)))
defined = set(re.findall(r"^(\w+)\(\)\s*\{", source, re.M))
check(steps and steps <= defined, "every step in IMAGES is defined in the script: %s (missing %s)"
      % (sorted(steps), sorted(steps - defined)))
