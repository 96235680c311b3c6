#!/usr/bin/env python3
"""Lists C++ functions whose body is longer than a limit; exit 1 if there is one.

usage: scripts/function_size.py LIMIT DIR_OR_FILE...

A function is found by its head (a line ending in `) {` or `) const {`, not a
control statement, a class or a namespace) and measured to its matching brace,
lambdas included. The framework keeps every function at most 120 lines
(CTest framework_function_size)."""
import pathlib
import re
import sys

HEAD = re.compile(r'\)\s*(const)?\s*(noexcept)?\s*(override)?\s*(->\s*[\w:<>]+)?\s*\{$')
NOT_A_FUNCTION = re.compile(r'\s*(namespace|struct|class|enum|union|extern)\b')
CONTROL = re.compile(r'=\s*\{$|\b(if|for|while|switch|else|do|try|catch)\b')


def strip(line):
    line = re.sub(r'//.*', '', line)
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    return re.sub(r"'(\\.|[^'\\])*'", "''", line)


def long_functions(path, limit):
    lines = path.read_text().split('\n')
    depth, start, head, start_depth = 0, None, '', 0
    for i, raw in enumerate(lines):
        code = strip(raw)
        s = code.strip()
        if (start is None and HEAD.search(s) and not NOT_A_FUNCTION.match(code)
                and not CONTROL.search(code)):
            start, head, start_depth = i, s, depth
        depth += code.count('{') - code.count('}')
        if start is not None and depth <= start_depth:
            if i - start + 1 > limit:
                yield f'{path}:{start + 1}: {i - start + 1} lines: {head[:80]}'
            start = None


def main():
    limit = int(sys.argv[1])
    files = []
    for a in sys.argv[2:]:
        p = pathlib.Path(a)
        files += sorted(p.rglob('*.cpp')) + sorted(p.rglob('*.hpp')) if p.is_dir() else [p]
    found = [f for p in files for f in long_functions(p, limit)]
    print('\n'.join(found) if found else f'no function over {limit} lines')
    return 1 if found else 0


if __name__ == '__main__':
    sys.exit(main())
