package io.github.cnl.tasks;

import io.github.cnl.core.LearnerStatistics;
import java.util.Objects;

/**
 * What one {@link Episode} measured: the statistics of the task's error over the goals, the
 * learner's counters at the end of the learning, and the wall time of each phase.
 *
 * @param meanError the mean of the error over the goals
 * @param medianError the median of the error over the goals
 * @param stdError the sample standard deviation of the error over the goals (0 for one goal)
 * @param p95Error the 95th percentile of the error over the goals ({@link SampleSummary#p95()})
 * @param learner the learner's counters at the end of the learning phase
 * @param learningSeconds wall time of the learning phase, in seconds
 * @param exploitationSeconds wall time of the exploitation phase, in seconds
 */
public record EpisodeOutcome(
        double meanError,
        double medianError,
        double stdError,
        double p95Error,
        LearnerStatistics learner,
        double learningSeconds,
        double exploitationSeconds) {

    /**
     * Requires the counters.
     *
     * @param meanError the mean of the error over the goals
     * @param medianError the median of the error over the goals
     * @param stdError the sample standard deviation of the error over the goals (0 for one goal)
     * @param p95Error the 95th percentile of the error over the goals
     * @param learner the learner's counters at the end of the learning phase
     * @param learningSeconds wall time of the learning phase, in seconds
     * @param exploitationSeconds wall time of the exploitation phase, in seconds
     */
    public EpisodeOutcome {
        Objects.requireNonNull(learner, "learner");
    }

    /** {@return this outcome with both wall times set to 0, so that outcomes of the same seed compare equal} */
    public EpisodeOutcome withoutTimes() {
        return new EpisodeOutcome(meanError, medianError, stdError, p95Error, learner, 0, 0);
    }
}
