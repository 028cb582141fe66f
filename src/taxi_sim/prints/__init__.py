"""Text output for people: run summaries and tables."""
