#!/usr/bin/python3
"""Validates polyaudit outputs against docs/schema/.

usage: validate.py SCHEMA FILE...   (SCHEMA: case, log-record, report,
corpus-entry, checkpoint). A FILE of JSON Lines is validated line by line;
a FILE of one document as a whole. Prints one line per invalid record and
exits 1 if any; exits 2 on bad usage.
"""
import json
import pathlib
import sys

import jsonschema

SCHEMA_DIR = pathlib.Path(__file__).resolve().parents[2] / "docs" / "schema"


def validator(name):
    store = {}
    for path in SCHEMA_DIR.glob("*.schema.json"):
        schema = json.loads(path.read_text())
        jsonschema.Draft202012Validator.check_schema(schema)
        store[schema["$id"]] = schema
    schema = json.loads((SCHEMA_DIR / f"{name}.schema.json").read_text())
    resolver = jsonschema.RefResolver.from_schema(schema, store=store)
    return jsonschema.Draft202012Validator(schema, resolver=resolver)


def records(path):
    text = pathlib.Path(path).read_text()
    try:
        yield 1, json.loads(text)
        return
    except json.JSONDecodeError:
        pass
    for line, row in enumerate(text.splitlines(), 1):
        if row.strip():
            yield line, json.loads(row)


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    v = validator(argv[1])
    bad = checked = 0
    for path in argv[2:]:
        for line, value in records(path):
            checked += 1
            for error in v.iter_errors(value):
                bad += 1
                where = "/".join(str(p) for p in error.absolute_path)
                print(f"{path}:{line}: {argv[1]}: at '{where}': {error.message[:300]}")
    print(f"schema {argv[1]}: {checked} records, {bad} errors")
    return 1 if bad or not checked else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
