// Removed once the analyzers have sources of their own.
