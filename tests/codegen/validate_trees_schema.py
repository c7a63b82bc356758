#!/usr/bin/env python3
"""Every tree file under trees/<family>/ names its schema ($schema) and is valid against it.

Usage: validate_trees_schema.py SOURCE_ROOT [TREES_DIR]

TREES_DIR (default SOURCE_ROOT/trees) holds the family folders; the schemas are always
SOURCE_ROOT/trees/schema/. <family>/family.json must name ../schema/family.schema.json, every other
trees/<family>/*.json ../schema/tree.schema.json (trees/schema/, JSON Schema draft 2020-12).
Exit status 0 when all hold, 1 with one line per problem (file, JSON path, message) otherwise,
2 on a usage error. otg-codegen --check validates much more (names, expressions, reachability);
this checks that the published schemas describe the files that are actually there.
"""
import glob
import json
import os
import sys


def main(argv):
    if len(argv) not in (2, 3) or argv[1] in ("-h", "--help"):
        usage = len(argv) == 2 and argv[1] in ("-h", "--help")
        print(__doc__.strip(), file=sys.stdout if usage else sys.stderr)
        return 0 if usage else 2
    try:
        import jsonschema
    except ImportError:
        # an interpreter other than Debian's (e.g. pyenv's) without the module: Debian's package
        # (python3-jsonschema, pure Python) is used from its own folder
        sys.path.append("/usr/lib/python3/dist-packages")
        try:
            import jsonschema
        except ImportError:
            print("validate_trees_schema: the Python module jsonschema is missing (Debian: python3-jsonschema)",
                  file=sys.stderr)
            return 2
    root = argv[1]
    schema_dir = os.path.join(root, "trees", "schema")
    schemas = {}
    for name in ("tree", "family"):
        path = os.path.join(schema_dir, name + ".schema.json")
        with open(path, encoding="utf-8") as f:
            schemas[name] = json.load(f)
        jsonschema.Draft202012Validator.check_schema(schemas[name])
    trees_dir = argv[2] if len(argv) == 3 else os.path.join(root, "trees")
    files = sorted(glob.glob(os.path.join(trees_dir, "*", "*.json")))
    files = [f for f in files if os.path.basename(os.path.dirname(f)) != "schema"]
    problems = []
    for path in files:
        rel = os.path.relpath(path, os.path.dirname(trees_dir))
        kind = "family" if os.path.basename(path) == "family.json" else "tree"
        with open(path, encoding="utf-8") as f:
            try:
                doc = json.load(f)
            except json.JSONDecodeError as e:
                problems.append(f"{rel}: not JSON: {e}")
                continue
        want = f"../schema/{kind}.schema.json"
        if doc.get("$schema") != want:
            problems.append(f"{rel}: field $schema is {json.dumps(doc.get('$schema'))}, expected \"{want}\"")
        validator = jsonschema.Draft202012Validator(schemas[kind])
        for err in sorted(validator.iter_errors(doc), key=lambda e: list(e.absolute_path)):
            where = "/".join(str(p) for p in err.absolute_path) or "(top level)"
            problems.append(f"{rel}: {where}: {err.message}")
    if not files:
        problems.append(f"no tree files under {trees_dir}")
    for p in problems:
        print(p, file=sys.stderr)
    print(f"{len(files)} tree files checked against {schema_dir}, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
