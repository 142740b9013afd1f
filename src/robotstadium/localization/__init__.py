"""localization stage."""
