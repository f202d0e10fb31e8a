"""The app's GUI panels, one per file: stance, contacts, wrench slice, validation, files."""
