"""Rewrites one section of a Markdown file (docs/performance.md) between its two marker
comments, atomically (a temporary file, then a rename), for the bench scripts."""
import os
import sys


def replace_section(path, markers, text):
    """Replaces markers[0] ... markers[1] (both kept) in the file at `path` with `text`,
    which must start with markers[0] and end with markers[1]. Exits with a message if the
    file lacks either marker."""
    with open(path) as f:
        doc = f.read()
    if markers[0] not in doc or markers[1] not in doc:
        sys.exit('%s: %s has no %s ... %s section' % (os.path.basename(sys.argv[0]), path, *markers))
    head, rest = doc.split(markers[0], 1)
    tail = rest.split(markers[1], 1)[1]
    tmp = path + '.tmp'
    with open(tmp, 'w') as f:
        f.write(head + text + tail)
    os.replace(tmp, path)
