#!/usr/bin/env python3
"""Validates worldstate frames (one JSON object per line of FRAMES) against the
MSLWMD schema. Prints "valid N" and exits 0 if every frame validates; else
names the first bad frame's line and what is wrong, and exits 1."""
import json
import sys

import jsonschema


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: validate_worldstate.py SCHEMA FRAMES")
    with open(sys.argv[1]) as f:
        schema = json.load(f)
    validator = jsonschema.Draft7Validator(schema)
    count = 0
    with open(sys.argv[2]) as f:
        for number, line in enumerate(f, 1):
            if not line.strip():
                continue
            frame = json.loads(line)
            errors = sorted(validator.iter_errors(frame), key=lambda e: list(e.path))
            if errors:
                e = errors[0]
                print(f"{sys.argv[2]}:{number}: invalid at {list(e.path)}: {e.message}")
                sys.exit(1)
            if frame.get("type") != "worldstate":
                print(f"{sys.argv[2]}:{number}: type is {frame.get('type')!r}, expected 'worldstate'")
                sys.exit(1)
            count += 1
    print(f"valid {count}")


if __name__ == "__main__":
    main()
