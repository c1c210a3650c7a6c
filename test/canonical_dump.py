#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Prints a YAML or JSON file as the canonical text of test/storage_crosscheck.cpp, so that a
test can compare what PyYAML (or Python's json) reads with what cv::FileStorage reads.

    canonical_dump.py yaml|json FILE
Exit 0 with the canonical text on stdout; 1 with the reader's error on stderr; 3 when PyYAML is
not installed (the caller skips)."""
import json
import sys


def canon(value):
    if isinstance(value, bool):
        return "b:%s" % value  # a YAML 1.1 boolean where a string was meant
    if isinstance(value, int):
        return "i:%d" % value
    if isinstance(value, float):
        return "r:%.17g" % value
    if isinstance(value, str):
        return "s:" + value.encode("utf-8").hex()
    if value is None:
        return "null"
    if isinstance(value, list):
        return "[" + "".join(canon(v) + "," for v in value) + "]"
    if isinstance(value, dict):
        return "{" + "".join(canon(k) + ":" + canon(v) + "," for k, v in value.items()) + "}"
    return "other:" + type(value).__name__


def main():
    kind, path = sys.argv[1], sys.argv[2]
    with open(path, encoding="utf-8") as f:
        text = f.read()
    if kind == "json":
        data = json.loads(text)
    else:
        try:
            import yaml
        except ImportError:
            sys.stderr.write("python3-yaml is not installed\n")
            return 3
        data = yaml.safe_load(text)
    sys.stdout.write(canon(data))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except Exception as e:  # the reader's own error, for the test's message
        sys.stderr.write("%s: %s\n" % (type(e).__name__, e))
        sys.exit(1)
