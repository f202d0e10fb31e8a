"""Balance: dynamics."""
