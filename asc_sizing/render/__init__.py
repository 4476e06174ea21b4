"""Output formats. Each renderer turns a result object into text or a rich renderable and
never prints; the CLI decides where it goes."""
