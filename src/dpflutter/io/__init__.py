"""Output files: written atomically (temporary file in the same folder, then a rename)."""
