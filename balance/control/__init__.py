"""Balance: control."""
