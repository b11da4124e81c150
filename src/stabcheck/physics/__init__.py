"""The numeric core: equations of motion, axes, non-dimensional parameters, asymptotic formulas, characteristics,
identification (the subpackage physics.identification, one stage with one public face), shapes, stacks, and
why an analysis failed (physics.failure). Plain numpy; no YAML, click or rich, and nothing of io, envelope, rules
or report (the import-linter contracts of pyproject.toml)."""
