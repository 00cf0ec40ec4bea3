package io.github.cnl.core;

/** The judgement of a context in one learning cycle (docs/SPECIFICATION.md §5, step 2). */
enum Judgement {
    /** Not valid for the situation: not judged. */
    NONE,
    /** Valid, error within the margin. */
    GOOD,
    /** Valid, error beyond the margin. */
    BAD
}
