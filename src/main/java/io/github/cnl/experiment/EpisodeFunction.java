package io.github.cnl.experiment;

/**
 * Runs one episode of a {@link Study}: reads its parameters from the cell by axis, draws every
 * random stream from the seed, and returns one value per metric of the study. Called from several
 * threads at once, so it must keep no shared mutable state; the same cell and seed must give the
 * same values, wall times aside.
 */
@FunctionalInterface
public interface EpisodeFunction {

    /**
     * {@return the values of the study's metrics}
     *
     * @param cell the parameter values, by axis
     * @param seed the episode's seed ({@link SeedPlan})
     * @throws IllegalArgumentException if the cell's values do not make a valid episode
     */
    Measures run(Cell cell, long seed);

    /**
     * Checks, before any episode runs, that a cell makes a valid episode; by default nothing
     * more than its axes check.
     *
     * @param cell a cell of the study
     * @throws IllegalArgumentException naming the value refused
     */
    default void check(Cell cell) {
    }
}
