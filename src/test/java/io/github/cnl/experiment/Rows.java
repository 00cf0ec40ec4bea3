package io.github.cnl.experiment;

import io.github.cnl.tasks.arm.GoalSampling;

/** Hand-made rows for tests that need no learner. */
final class Rows {

    static final GridCell CELL = new GridCell(2, 50, 0.03, 0, 1, 0.1, 50, 20, GoalSampling.AREA);

    private Rows() {
    }

    static EpisodeRow row(GridCell cell, int episode, double meanError) {
        return new EpisodeRow(cell, episode, 1000L + episode, meanError, meanError / 2, 0.005, 10 + episode,
                5, 9, 1.5, 12, 2, 3, 40, 6, 0, 0.25, 0.01);
    }

    static EpisodeRow row(int episode, double meanError) {
        return row(CELL, episode, meanError);
    }
}
