"""Balance: posture."""
