#!/usr/bin/env python3
"""The size rule of docs/architecture.md section 7: no function over 150 lines,
no file over 700, under the folders given (common/ by default).

A function is a brace block opened at namespace or class scope after a header
that ends in a parameter list (with its qualifiers); its length counts from
the header's first line to the closing brace. Comments and literals are
blanked first so that their braces do not count.

  sizes.py ROOT [--folder common] [--max-function 150] [--max-file 700]
Prints each offender as path:line: name (N lines); exit 1 if any.
"""
import argparse
import pathlib
import re
import sys

SCOPE = re.compile(r"^(?:template\s*<.*>\s*)?(?:namespace\b|extern\s*\"C\"|"
                   r"(?:struct|class|union)\b[^()]*$)", re.S)
NAME = re.compile(r"([~\w:]+(?:operator\s*\S+?)?)\s*\(")


def blank_comments_and_literals(text):
    """The text with comments, strings and chars replaced by spaces
    (newlines kept, so that line numbers stay)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i) and re.match(r'R"([^(\s]*)\(', text[i:]):
            delim = re.match(r'R"([^(\s]*)\(', text[i:]).group(1)
            j = text.find(")" + delim + '"', i)
            j = n if j < 0 else j + len(delim) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'" and not (c == "'" and i > 0 and text[i - 1].isalnum()):
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (min(j + 1, n) - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(text):
    """(first line, last line, name) of every function body in the text."""
    code = blank_comments_and_literals(text)
    stack = []  # per open brace: "scope", "function" or "other"
    header_start = 0  # where the text before the next brace began
    found = []
    for i, c in enumerate(code):
        if c in ";}":
            if c == "}" and stack:
                kind, start, name = stack.pop()
                if kind == "function":
                    found.append((code.count("\n", 0, start) + 1, code.count("\n", 0, i) + 1, name))
            header_start = i + 1
        elif c == "{":
            header = code[header_start:i].strip()
            # Skip leading access labels and preprocessor lines.
            header = re.sub(r"^(?:(?:public|private|protected)\s*:\s*|#[^\n]*\n\s*)+", "", header)
            at_scope = all(k == "scope" for k, _, _ in stack)
            if SCOPE.match(header):
                stack.append(("scope", i, ""))
            elif at_scope and re.search(r"\)[^()=]*$", header) and "=" not in header.split("(")[0]:
                m = NAME.search(header)
                start = header_start + (len(code[header_start:i]) - len(code[header_start:i].lstrip()))
                stack.append(("function", start, m.group(1) if m else "?"))
            else:
                stack.append(("other", i, ""))
            header_start = i + 1
    return found


def self_test():
    """The measure on a text of known lengths: a 151-line function (with a
    lambda, braces in a string, a comment and a raw string), a member
    function in a class, a struct initializer (not a function)."""
    body = ["  auto f = [&](int x) { return x; };", '  const char* s = "{{{";', "  // }}", '  auto r = R"({)";']
    body += ["  ++n;"] * (151 - 2 - len(body))
    text = "namespace a {\nint long_one(int n) {\n" + "\n".join(body) + "\n}\n"
    text += "struct S {\n  int get() const {\n    return 1;\n  }\n};\nconst S table[] = {{}, {}};\n}  // namespace a\n"
    found = {name: last - first + 1 for first, last, name in functions(text)}
    assert found == {"long_one": 151, "get": 3}, found


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("root")
    ap.add_argument("--folder", action="append")
    ap.add_argument("--max-function", type=int, default=150)
    ap.add_argument("--max-file", type=int, default=700)
    ap.add_argument("--list", action="store_true", help="print every function's length, longest first")
    a = ap.parse_args()
    self_test()
    root = pathlib.Path(a.root)
    offenders, every = [], []
    for folder in a.folder or ["common"]:
        for path in sorted((root / folder).rglob("*")):
            if path.suffix not in (".cpp", ".hpp", ".h", ".cc"):
                continue
            text = path.read_text()
            rel = path.relative_to(root)
            lines = text.count("\n")
            if lines > a.max_file:
                offenders.append(f"{rel}: file of {lines} lines (at most {a.max_file})")
            for first, last, name in functions(text):
                length = last - first + 1
                every.append((length, f"{rel}:{first}: {name}"))
                if length > a.max_function:
                    offenders.append(f"{rel}:{first}: {name} ({length} lines, at most {a.max_function})")
    if a.list:
        for length, where in sorted(every, reverse=True)[:40]:
            print(f"{length:5d} {where}")
    for o in offenders:
        print(o)
    print(f"sizes: {len(every)} functions; {len(offenders)} over the rule")
    return 1 if offenders else 0


if __name__ == "__main__":
    sys.exit(main())
