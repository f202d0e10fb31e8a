"""Balance: sim."""
