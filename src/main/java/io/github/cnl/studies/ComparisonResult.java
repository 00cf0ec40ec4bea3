package io.github.cnl.studies;

import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.Row;
import java.util.Objects;

/**
 * One row of {@code compare.csv} read by name: how one method did on one episode. Errors are
 * goal errors E_T, fractions of the reachable diameter (not percent).
 *
 * @param method the method's name, followed by {@code  k=A} for a row after A attempts of a method
 *     that executes (e.g. {@code closed-loop k=3})
 * @param joints the arm's number of joints
 * @param episode the episode's index within its cell, from 0
 * @param seed the episode's seed
 * @param meanError the mean goal error over the episode's goals
 * @param medianError the median goal error (the mean of the two middle ones for an even count)
 * @param stdError the sample standard deviation of the goal errors, 0 for one goal
 * @param trainSeconds the training time, in seconds
 * @param queryMillis the mean time of one answer, in milliseconds
 */
record ComparisonResult(String method, int joints, int episode, long seed, double meanError,
        double medianError, double stdError, double trainSeconds, double queryMillis) {

    /**
     * Checks the values.
     *
     * @param method the method's name
     * @param joints the arm's number of joints
     * @param episode the episode's index within its cell, from 0
     * @param seed the episode's seed
     * @param meanError the mean goal error over the episode's goals
     * @param medianError the median goal error
     * @param stdError the sample standard deviation of the goal errors
     * @param trainSeconds the training time, in seconds
     * @param queryMillis the mean time of one answer, in milliseconds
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
     * @param row a row of the comparison study ({@link ArmStudies#comparisonSchema()})
     * @return its values
     * @throws IllegalArgumentException if the row is not of that study
     */
    public static ComparisonResult of(Row row) {
        Cell c = row.cell();
        int attempts = c.get(ArmAxes.ATTEMPTS);
        String method = AnswerMethods.of(c).name() + (attempts > 0 ? " k=" + attempts : "");
        return new ComparisonResult(method, c.get(ArmAxes.JOINTS), row.episode(), row.seed(),
                row.get(ComparisonEpisode.MEAN_ERROR), row.get(ComparisonEpisode.MEDIAN_ERROR),
                row.get(ComparisonEpisode.STD_ERROR), row.get(ComparisonEpisode.TRAIN_S),
                row.get(ComparisonEpisode.QUERY_MS));
    }
}
