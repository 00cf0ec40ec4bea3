package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.studies.ArmStudies;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class SweepRunnerTest {

    private static final EpisodeFunction LEARNING = ArmStudies.sweep().function();

    private static List<PlannedEpisode> tiny() {
        return new SeedPlan(3, 2).episodes(TinySweeps.grid(List.of(2), List.of(0.0, 4.0)).cells());
    }

    @Test
    void run_handsEveryRowToTheSinkOnce() throws Exception {
        List<Row> rows = new ArrayList<>();
        new SweepRunner(LEARNING, 2).run(tiny(), rows::add, Progress.silent());
        assertEquals(tiny().stream().map(PlannedEpisode::key).toList(),
                rows.stream().map(Row::key).sorted().toList());
    }

    @Test
    void run_failure_namesTheEpisode() {
        PlannedEpisode second = tiny().get(1);
        EpisodeFunction failing = (cell, seed) -> {
            if (seed == second.seed()) {
                throw new IllegalStateException("boom");
            }
            return LEARNING.run(cell, seed);
        };
        EpisodeFailure e = assertThrows(EpisodeFailure.class, () -> new SweepRunner(failing, 1).run(tiny(), row -> { }, Progress.silent()));
        assertTrue(e.getMessage().contains("episode=1") && e.getMessage().contains("boom"), e.getMessage());
    }

    @Test
    void run_missingMetric_failsTheEpisode() {
        EpisodeFunction incomplete = (cell, seed) -> Measures.builder().put("mean_error", 0.1).build();
        EpisodeFailure e = assertThrows(EpisodeFailure.class,
                () -> new SweepRunner(incomplete, 1).run(tiny(), row -> { }, Progress.silent()));
        assertTrue(e.getMessage().contains("expected the metrics"), e.getMessage());
    }

    @Test
    void threadsBelowOne_throws() {
        assertThrows(IllegalArgumentException.class, () -> new SweepRunner(LEARNING, 0));
    }
}
