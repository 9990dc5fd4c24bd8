#!/usr/bin/env python3
"""Prints a student file in which only exercise N is written, as the
reference writes it: the reference solution with the body of every other
exercise replaced by the student file's todo!().

usage: only-one.py REFERENCE STUDENT N"""
import re
import sys

reference, student, n = open(sys.argv[1]).read(), open(sys.argv[2]).read(), int(sys.argv[3])
todos = dict(
    (m.group(2), (int(m.group(1)), m.group(0)))
    for m in re.finditer(r'todo!\("exercise (\d+): \w+::(\w+)[^"]*"\)', student)
)
out = reference
for name, (number, todo) in todos.items():
    if number == n:
        continue
    start = re.search(r"^pub fn " + name + r"\b", out, re.M)
    if not start:
        sys.exit(f"no `pub fn {name}` in {sys.argv[1]}")
    # The body starts at the first `{` that ends a line of the signature.
    body = re.compile(r"\{\n").search(out, start.end()).start()
    depth, k = 0, body
    while True:
        depth += {"{": 1, "}": -1}.get(out[k], 0)
        if depth == 0:
            break
        k += 1
    out = out[:body] + "{\n    " + todo + "\n}" + out[k + 1 :]
sys.stdout.write("#![allow(unused_variables, unused_imports, dead_code)]\n" + out)
