#!/usr/bin/env python3
"""Puts a generated block into a Markdown file between <!-- NAME:begin --> and
<!-- NAME:end --> (the block carries both markers), or appends it when the file
has none yet; the rest of the file stays as it is.

    doc_section.py NAME BLOCK_FILE DOC_FILE
"""
import re
import sys

name, block_file, doc_file = sys.argv[1:4]
block = open(block_file).read().rstrip("\n")
doc = open(doc_file).read()
pattern = re.compile(rf"<!-- {re.escape(name)}:begin -->.*?<!-- {re.escape(name)}:end -->", re.S)
doc = pattern.sub(lambda m: block, doc) if pattern.search(doc) else doc.rstrip("\n") + "\n\n" + block + "\n"
open(doc_file, "w").write(doc)
