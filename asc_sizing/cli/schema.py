"""``asc schema``: the config's JSON Schema, for editors and validation in CI."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from asc_sizing.cli.app import app
from asc_sizing.cli.common import write_output


@app.command("schema")
def schema(
    output: Path = typer.Option(None, "-o", "--output", help="Write to FILE instead of stdout."),
) -> None:
    """Print the JSON Schema of the spec YAML (point your editor's YAML plugin at it)."""
    from asc_sizing.spec.models import Config

    doc = Config.model_json_schema()
    doc["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    doc["title"] = "asc-sizing spec"
    write_output(json.dumps(doc, indent=2, sort_keys=True) + "\n", output)
