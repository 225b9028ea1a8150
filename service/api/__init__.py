"""HTTP routes, one module per resource: thin, schema -> model -> schema."""
