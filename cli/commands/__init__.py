"""One thin module per `stancelab` command."""
