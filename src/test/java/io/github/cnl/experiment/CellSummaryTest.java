package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import org.junit.jupiter.api.Test;

class CellSummaryTest {

    private static final Cell CELL = TinySweeps.grid(List.of(2), List.of(0.0)).cells().get(0);
    private static final Cell BIG = TinySweeps.grid(List.of(6), List.of(0.0)).cells().get(0);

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
        CellSummary s = CellSummary.of(CELL, List.of(TinySweeps.row(CELL, 0, 1, 0.02), TinySweeps.row(CELL, 1, 2, 0.04)));
        assertEquals(2, s.episodes());
        assertEquals(0.03, s.metric("mean_error").mean(), 1e-15);
        assertEquals(Math.sqrt(2) * 0.01, s.metric("mean_error").std(), 1e-15);
        assertEquals(0.015, s.metric("median_error").mean(), 1e-15);
        assertEquals(10.5, s.metric("contexts").mean(), 1e-15);
        assertEquals(0, s.metric("endogenous_kept").std());
        assertThrows(IllegalArgumentException.class, () -> s.metric("nothing"));
    }

    @Test
    void byCell_groupsAndSorts() {
        List<CellSummary> s = CellSummary.byCell(List.of(TinySweeps.row(BIG, 0, 1, 0.1), TinySweeps.row(CELL, 0, 2, 0.2),
                TinySweeps.row(CELL, 1, 3, 0.4)));
        assertEquals(List.of(CELL, BIG), s.stream().map(CellSummary::cell).toList());
        assertEquals(List.of(2, 1), s.stream().map(CellSummary::episodes).toList());
    }

    @Test
    void of_rowOfAnotherCell_throws() {
        assertThrows(IllegalArgumentException.class, () -> CellSummary.of(CELL, List.of(TinySweeps.row(BIG, 0, 1, 0.1))));
    }
}
