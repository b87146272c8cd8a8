"""The REST reference in Markdown from the service's OpenAPI description
(`wmrlab.api.app.create_app().openapi()`)."""

from __future__ import annotations

from collections import defaultdict

_METHODS = ("get", "post", "put", "patch", "delete")


def _schema_name(schema: dict) -> str:
    """A parameter's or body's schema as a short type: `integer`, `string | null`, `JobPublic`."""
    if "$ref" in schema:
        name = schema["$ref"].rsplit("/", 1)[-1]
        return f"[{name}](#{name.lower()})"
    for combinator in ("anyOf", "oneOf"):
        if combinator in schema:
            return " \\| ".join(_schema_name(s) for s in schema[combinator])
    if schema.get("type") == "array":
        return f"array of {_schema_name(schema.get('items', {}))}"
    if "enum" in schema:
        return " \\| ".join(f"`{v}`" for v in schema["enum"])
    return schema.get("type", "any")


def _cell(text: str) -> str:
    return text.replace("\n", " ").replace("|", "\\|")


def _operation(path: str, method: str, operation: dict) -> str:
    lines = [f"### `{method.upper()} {path}`", ""]
    if operation.get("description") or operation.get("summary"):
        lines += [operation.get("description") or operation["summary"], ""]
    parameters = operation.get("parameters", [])
    if parameters:
        lines += ["| parameter | in | type | required |", "|---|---|---|---|"]
        lines += [f"| `{p['name']}` | {p['in']} | {_schema_name(p.get('schema', {}))} | "
                  f"{'yes' if p.get('required') else 'no'} |" for p in parameters]
        lines.append("")
    body = operation.get("requestBody", {}).get("content", {})
    for media, content in body.items():
        lines += [f"Body ({media}): {_schema_name(content.get('schema', {}))}", ""]
    responses = operation.get("responses", {})
    if responses:
        lines += ["| status | meaning | body |", "|---|---|---|"]
        for status, response in responses.items():
            schemas = [c.get("schema", {}) for c in response.get("content", {}).values()]
            shape = " ".join(_schema_name(s) for s in schemas if s) or ""
            lines.append(f"| {status} | {_cell(response.get('description', ''))} | {shape} |")
        lines.append("")
    return "\n".join(lines)


def _component(name: str, schema: dict) -> str:
    lines = [f"### {name}", ""]
    if schema.get("description"):
        lines += [_cell(schema["description"]), ""]
    properties = schema.get("properties", {})
    required = set(schema.get("required", ()))
    if properties:
        lines += ["| property | type | required |", "|---|---|---|"]
        lines += [f"| `{key}` | {_schema_name(value)} | {'yes' if key in required else 'no'} |"
                  for key, value in properties.items()]
    elif "enum" in schema:
        lines.append("One of " + ", ".join(f"`{v}`" for v in schema["enum"]) + ".")
    else:
        lines.append(f"Type: {_schema_name(schema)}.")
    return "\n".join(lines) + "\n"


def rest_reference(spec: dict) -> str:
    """Every operation grouped by its tag, then every schema the operations name."""
    by_tag: dict[str, list[str]] = defaultdict(list)
    for path, item in spec["paths"].items():
        for method in _METHODS:
            if method in item:
                tag = (item[method].get("tags") or ["other"])[0]
                by_tag[tag].append(_operation(path, method, item[method]))
    parts = []
    for tag in sorted(by_tag):
        parts.append(f"## {tag}\n\n" + "\n".join(by_tag[tag]))
    schemas = spec.get("components", {}).get("schemas", {})
    parts.append("## Schemas\n\n" + "\n".join(_component(n, s) for n, s in sorted(schemas.items())))
    return "\n\n".join(parts)
