package io.github.cnl.experiment;

import java.util.function.ToDoubleFunction;

/** The result columns of {@code episodes.csv} that {@code summary.csv} averages, in its order. */
public enum EpisodeMetric {
    /** Mean goal error. */
    MEAN_ERROR("mean_error", EpisodeRow::meanError),
    /** Median goal error. */
    MEDIAN_ERROR("median_error", EpisodeRow::medianError),
    /** Standard deviation of the goal error within an experience. */
    STD_ERROR("std_error", EpisodeRow::stdError),
    /** Contexts alive at the end. */
    CONTEXTS("contexts", EpisodeRow::contexts),
    /** Endogenous situations kept. */
    ENDOGENOUS_KEPT("endogenous_kept", EpisodeRow::endogenousKept),
    /** Endogenous situations proposed. */
    ENDOGENOUS_PROPOSED("endogenous_proposed", EpisodeRow::endogenousProposed),
    /** Mean neighbourhood size. */
    MEAN_NEIGHBORHOOD("mean_neighborhood", EpisodeRow::meanNeighborhood),
    /** Contexts created. */
    CREATED("created", EpisodeRow::created),
    /** Contexts destroyed. */
    DESTROYED("destroyed", EpisodeRow::destroyed),
    /** Range extensions. */
    EXTENSIONS("extensions", EpisodeRow::extensions),
    /** Good judgements. */
    GOOD("good", EpisodeRow::good),
    /** Bad judgements. */
    BAD("bad", EpisodeRow::bad),
    /** Failed local model fits. */
    FAILED_FITS("failed_fits", EpisodeRow::failedFits),
    /** Learning wall time in seconds. */
    LEARNING_S("learning_s", EpisodeRow::learningSeconds),
    /** Exploitation wall time in seconds. */
    EXPLOITATION_S("exploitation_s", EpisodeRow::exploitationSeconds);

    private final String column;
    private final ToDoubleFunction<EpisodeRow> value;

    EpisodeMetric(String column, ToDoubleFunction<EpisodeRow> value) {
        this.column = column;
        this.value = value;
    }

    /** @return the column's name in {@code episodes.csv} */
    public String column() {
        return column;
    }

    /**
     * @param row a row
     * @return this metric's value in it
     */
    public double of(EpisodeRow row) {
        return value.applyAsDouble(row);
    }
}
