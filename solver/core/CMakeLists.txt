# core: added by the core-solver work
