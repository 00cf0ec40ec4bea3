package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.cnl.tasks.arm.GoalSampling;
import java.util.List;
import org.junit.jupiter.api.Test;

class CellSummaryTest {

    @Test
    void meanStd_usesTheSampleDeviation() {
        MeanStd m = MeanStd.of(new double[] {1, 2, 3, 4});
        assertEquals(2.5, m.mean(), 1e-15);
        // squares about the mean: 2.25 + 0.25 + 0.25 + 2.25 = 5, over n - 1 = 3
        assertEquals(Math.sqrt(5.0 / 3.0), m.std(), 1e-15);
    }

    @Test
    void meanStd_oneValue_hasZeroDeviation() {
        assertEquals(new MeanStd(0.7, 0), MeanStd.of(new double[] {0.7}));
    }

    @Test
    void meanStd_noValue_throws() {
        assertThrows(IllegalArgumentException.class, () -> MeanStd.of(new double[0]));
    }

    @Test
    void of_summarisesEveryMetric() {
        CellSummary s = CellSummary.of(Rows.CELL, List.of(Rows.row(0, 0.02), Rows.row(1, 0.04)));
        assertEquals(2, s.episodes());
        assertEquals(0.03, s.metric(EpisodeMetric.MEAN_ERROR).mean(), 1e-15);
        assertEquals(Math.sqrt(2) * 0.01, s.metric(EpisodeMetric.MEAN_ERROR).std(), 1e-15);
        assertEquals(0.015, s.metric(EpisodeMetric.MEDIAN_ERROR).mean(), 1e-15);
        assertEquals(10.5, s.metric(EpisodeMetric.CONTEXTS).mean(), 1e-15);
        assertEquals(0, s.metric(EpisodeMetric.ENDOGENOUS_KEPT).std());
    }

    @Test
    void byCell_groupsAndSorts() {
        GridCell big = new GridCell(6, 50, 0.03, 0, 1, 0.1, 50, 20, GoalSampling.AREA);
        List<CellSummary> s = CellSummary.byCell(List.of(Rows.row(big, 0, 0.1), Rows.row(0, 0.2), Rows.row(1, 0.4)));
        assertEquals(List.of(Rows.CELL, big), s.stream().map(CellSummary::cell).toList());
        assertEquals(List.of(2, 1), s.stream().map(CellSummary::episodes).toList());
    }

    @Test
    void of_rowOfAnotherCell_throws() {
        GridCell big = new GridCell(6, 50, 0.03, 0, 1, 0.1, 50, 20, GoalSampling.AREA);
        assertThrows(IllegalArgumentException.class, () -> CellSummary.of(Rows.CELL, List.of(Rows.row(big, 0, 0.1))));
    }
}
