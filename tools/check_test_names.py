#!/usr/bin/env python3
"""Fails when a Catch2 test's name holds ';', '[' or ']'.

catch_discover_tests hands each name back to the test binary as a filter, where ';' splits the
ctest list and brackets are tag syntax: such a test would run something else under its name.
Usage: tools/check_test_names.py FILE...
"""
import re
import sys

STRING = r'"((?:[^"\\]|\\.)*)"'
TEST_NAME = re.compile(r"TEST_CASE\(\s*((?:" + STRING + r"\s*)+)")  # adjacent literals concatenate


def test_names(path):
    with open(path, encoding="utf-8") as source:
        for match in TEST_NAME.finditer(source.read()):
            yield "".join(re.findall(STRING, match.group(1)))


names = [(path, name) for path in sys.argv[1:] for name in test_names(path)]
bad = [(path, name) for path, name in names if re.search(r"[][;]", name)]
for path, name in bad:
    print(f"check-format: {path}: the test name '{name}' holds ';', '[' or ']'", file=sys.stderr)
if bad:
    sys.exit(1)
print(f"check-format: {len(names)} test names, none with ';', '[' or ']'")
