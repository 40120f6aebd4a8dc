"""Repairs what openapi-python-client 0.29.1 gets wrong in the generated client, in place.

A model's `from_dict` keeps the incoming object in a local variable named `d`; a property named
`d` (the DH rows' `d`, the offset along z) is assigned to the same name, so reading the next
property fails (`'float' object has no attribute 'pop'`). The local variable is renamed.

Exits non-zero when a known defect is no longer found where expected, so that a generator
upgrade that fixed it (or changed its output) is noticed and this script revisited.
"""

import pathlib
import re
import sys

package = pathlib.Path(sys.argv[1])
shadowed = [p for p in sorted((package / "models").glob("*.py")) if '        d = d.pop("d")\n' in p.read_text()]
if not shadowed:
    sys.exit("fix_generated: no model assigns a property named `d` over its source dict any more: revisit this script")
for path in shadowed:
    text = path.read_text()
    head, sep, body = text.partition("    def from_dict(")
    end = body.find("\n    @property")
    method, rest = (body, "") if end < 0 else (body[:end], body[end:])
    method = method.replace("        d = dict(src_dict)\n", "        src = dict(src_dict)\n")
    method = re.sub(r'\bd\.pop\(', "src.pop(", method)
    method = method.replace(".additional_properties = d\n", ".additional_properties = src\n")
    path.write_text(head + sep + method + rest)
    print(f"fix_generated: {path.name}: from_dict reads from `src`, so the property `d` no longer shadows it")
