#!/usr/bin/env python3
"""Validates scene files against docs/scene.schema.json (Draft 2020-12).

Usage: validate_scenes.py SCHEMA FILE...

Prints one line per file: "FILE<TAB>valid", "FILE<TAB>invalid<TAB>why" or,
for a file that is not JSON, "FILE<TAB>not-json<TAB>why". Exits 0 when every
file was judged, 2 when the schema itself is not a valid Draft 2020-12
schema or python3-jsonschema is missing. (tests/scene_schema_test.cpp reads
the lines; the verdicts are its to judge.)
"""
import json
import sys

try:
    import jsonschema
except ImportError:
    print("validate_scenes.py: python3-jsonschema is not installed (scripts/bootstrap.sh installs it)", file=sys.stderr)
    sys.exit(2)


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    with open(sys.argv[1], encoding="utf-8") as f:
        schema = json.load(f)
    try:
        jsonschema.Draft202012Validator.check_schema(schema)
    except jsonschema.exceptions.SchemaError as e:
        print(f"{sys.argv[1]}: not a Draft 2020-12 schema: {e.message}", file=sys.stderr)
        return 2
    validator = jsonschema.Draft202012Validator(schema)
    for path in sys.argv[2:]:
        try:
            with open(path, encoding="utf-8") as f:
                scene = json.load(f)
        except (ValueError, UnicodeDecodeError) as e:
            print(f"{path}\tnot-json\t{e}")
            continue
        errors = sorted(validator.iter_errors(scene), key=lambda e: list(e.absolute_path))
        if errors:
            where = "/".join(str(p) for p in errors[0].absolute_path)
            print(f"{path}\tinvalid\t{where or '(root)'}: {errors[0].message}")
        else:
            print(f"{path}\tvalid")
    return 0


if __name__ == "__main__":
    sys.exit(main())
