package io.github.cnl.studies;

import java.util.Objects;

/**
 * What a method's answers to one episode's goals scored ({@link AnswerMethod#evaluate}).
 *
 * @param errors every goal's error in the order of the goals, a share of the reach's diameter
 *     ({@link AnswerData#error})
 * @param trainSeconds the learning's wall time, in seconds
 * @param queryMillis the mean wall time of one answer, in milliseconds
 */
public record AnsweredGoals(double[] errors, double trainSeconds, double queryMillis) {

    /**
     * Checks; keeps the array as given.
     *
     * @param errors every goal's error, at least one
     * @param trainSeconds the learning's wall time
     * @param queryMillis the mean wall time of one answer
     * @throws IllegalArgumentException if there is no error
     */
    public AnsweredGoals {
        Objects.requireNonNull(errors, "errors");
        if (errors.length == 0) {
            throw new IllegalArgumentException("errors must hold >= 1 goal's error, got 0");
        }
    }
}
