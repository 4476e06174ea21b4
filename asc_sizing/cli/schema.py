"""``asc schema``: the config's JSON Schema (for editors and CI), or its field reference."""

from __future__ import annotations

import json
from enum import Enum
from pathlib import Path

import typer

from asc_sizing.cli.app import app
from asc_sizing.cli.common import output_format, write_output
from asc_sizing.cli.params import output_option


class SchemaFormat(str, Enum):
    json = "json"
    markdown = "markdown"


@app.command("schema")
def schema(
    fmt: SchemaFormat = typer.Option(
        None,
        "--format",
        "-f",
        help="json: JSON Schema; markdown: field table. Default: from the extension of -o, else json.",
        show_default=False,
    ),
    output: Path = output_option("-o", "--output", help="Write to FILE instead of stdout."),
) -> None:
    """Print the JSON Schema of the spec YAML (point your editor's YAML plugin at it)."""
    fmt = output_format(tuple(f.value for f in SchemaFormat), fmt, output)
    if fmt == SchemaFormat.markdown.value:
        from asc_sizing.schema.reference_doc import config_reference_markdown

        write_output(config_reference_markdown(), output)
        return
    from asc_sizing.schema.models import Config

    doc = Config.model_json_schema()
    doc["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    doc["title"] = "asc-sizing spec"
    write_output(json.dumps(doc, indent=2, sort_keys=True) + "\n", output)
