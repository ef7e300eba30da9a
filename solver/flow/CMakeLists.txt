# flow: added by the core-solver work
