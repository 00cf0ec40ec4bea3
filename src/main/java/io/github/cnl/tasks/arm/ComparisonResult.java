package io.github.cnl.tasks.arm;

import io.github.cnl.tasks.SampleSummary;
import java.util.Objects;

/**
 * One row of {@code compare.csv}: how one method did on one experience. Errors are goal errors
 * E_T, fractions of the reachable diameter (not percent).
 *
 * @param method the method's name
 * @param joints the arm's number of joints
 * @param episode the experience's index within its number of joints, from 0
 * @param seed the experience's seed
 * @param meanError the mean goal error over the experience's goals
 * @param medianError the median goal error (the mean of the two middle ones for an even count)
 * @param stdError the sample standard deviation of the goal errors, 0 for one goal
 * @param trainSeconds the time {@link InverseModel#train} took, in seconds
 * @param queryMillis the mean time of one {@link InverseModel#solve}, in milliseconds
 */
public record ComparisonResult(String method, int joints, int episode, long seed, double meanError,
        double medianError, double stdError, double trainSeconds, double queryMillis) {

    /**
     * Checks the values.
     *
     * @param method the method's name
     * @param joints the arm's number of joints
     * @param episode the experience's index within its number of joints, from 0
     * @param seed the experience's seed
     * @param meanError the mean goal error over the experience's goals
     * @param medianError the median goal error (the mean of the two middle ones for an even count)
     * @param stdError the sample standard deviation of the goal errors, 0 for one goal
     * @param trainSeconds the time {@link InverseModel#train} took, in seconds
     * @param queryMillis the mean time of one {@link InverseModel#solve}, in milliseconds
     * @throws IllegalArgumentException if joints &lt; 1 or episode &lt; 0
     */
    public ComparisonResult {
        Objects.requireNonNull(method, "method");
        if (joints < 1) {
            throw new IllegalArgumentException("joints must be >= 1, got " + joints);
        }
        if (episode < 0) {
            throw new IllegalArgumentException("episode must be >= 0, got " + episode);
        }
    }

    /**
     * The row of one method on one experience, from the goal errors it made.
     *
     * @param method the method's name
     * @param joints the arm's number of joints
     * @param episode the experience's index
     * @param seed the experience's seed
     * @param errors the goal errors, at least one (not modified)
     * @param trainSeconds the training time in seconds
     * @param queryMillis the mean query time in milliseconds
     * @return the row, with the mean, median and sample standard deviation of {@code errors}
     * @throws IllegalArgumentException if there is no error
     */
    public static ComparisonResult of(String method, int joints, int episode, long seed, double[] errors,
            double trainSeconds, double queryMillis) {
        Objects.requireNonNull(errors, "errors");
        if (errors.length == 0) {
            throw new IllegalArgumentException("errors must hold >= 1 value, got 0");
        }
        SampleSummary summary = SampleSummary.of(errors);
        return new ComparisonResult(method, joints, episode, seed, summary.mean(), summary.median(),
                summary.std(), trainSeconds, queryMillis);
    }
}
