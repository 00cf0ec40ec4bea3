package io.github.cnl.tasks.table;

/** The order in which a {@link TableTask} hands its rows to the learner, pass after pass. */
public enum RowOrder {
    /**
     * Each pass over the rows follows a new random permutation drawn from the seeded generator
     * (the default): a sorted file does not reach the learner sorted.
     */
    SHUFFLED,
    /** The rows in the order of the file, every pass alike. */
    FILE
}
