package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.studies.ArmStudies;
import io.github.cnl.studies.ExperienceRunner;
import io.github.cnl.studies.LearningExperience;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class SweepRunnerTest {

    private static final ExperienceFunction LEARNING = ArmStudies.sweep(ExperienceRunner.learning()).function();

    private static List<PlannedExperience> tiny() {
        return new SeedPlan(3, 2).experiences(TinySweeps.grid(List.of(2), List.of(0.0, 4.0)).cells());
    }

    @Test
    void run_handsEveryRowToTheSinkOnce() throws Exception {
        List<Row> rows = new ArrayList<>();
        new SweepRunner(LEARNING, 2).run(tiny(), rows::add, Progress.silent());
        assertEquals(tiny().stream().map(PlannedExperience::key).toList(),
                rows.stream().map(Row::key).sorted().toList());
    }

    @Test
    void run_failure_namesTheExperience() {
        PlannedExperience second = tiny().get(1);
        ExperienceRunner failing = p -> {
            if (p.seed() == second.seed()) {
                throw new IllegalStateException("boom");
            }
            return LearningExperience.run(p);
        };
        ExperienceFailure e = assertThrows(ExperienceFailure.class, () -> new SweepRunner(
                ArmStudies.sweep(failing).function(), 1).run(tiny(), row -> { }, Progress.silent()));
        assertTrue(e.getMessage().contains("episode=1") && e.getMessage().contains("boom"), e.getMessage());
    }

    @Test
    void run_missingMetric_failsTheExperience() {
        ExperienceFunction incomplete = (cell, seed) -> Measures.builder().put("mean_error", 0.1).build();
        ExperienceFailure e = assertThrows(ExperienceFailure.class,
                () -> new SweepRunner(incomplete, 1).run(tiny(), row -> { }, Progress.silent()));
        assertTrue(e.getMessage().contains("expected the metrics"), e.getMessage());
    }

    @Test
    void threadsBelowOne_throws() {
        assertThrows(IllegalArgumentException.class, () -> new SweepRunner(LEARNING, 0));
    }
}
