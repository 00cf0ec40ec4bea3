package io.github.cnl.studies;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.EpisodeFunction;
import io.github.cnl.experiment.Grid;
import io.github.cnl.experiment.SeedPlan;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The comparison's reaching methods: one row per attempt count for the closed loop, attempts 0 for the others. */
class ReachingMethodsTest {

    private static final SeedPlan SEEDS = new SeedPlan(9_117, 2);

    private static Grid grid() {
        return ArmStudies.comparisonGrid().values(ArmAxes.JOINTS, List.of(3)).value(ArmAxes.TRAIN, 300)
                .value(ArmAxes.EXPLOIT, 30).values(ArmAxes.METHOD, List.of(AnswerMethods.NEAREST_NEIGHBOUR,
                        AnswerMethods.JACOBIAN, AnswerMethods.CLOSED_LOOP)).build();
    }

    @Test
    void theClosedLoopHasARowPerAttemptCountTheOthersAttemptsZero() {
        List<Cell> cells = grid().cells();
        assertEquals(2 + 4, cells.size(), cells.toString());
        for (Cell c : cells) {
            boolean executes = c.get(ArmAxes.METHOD) == AnswerMethods.CLOSED_LOOP;
            assertEquals(executes, c.get(ArmAxes.ATTEMPTS) > 0, c.toString());
        }
    }

    @Test
    void theClosedLoopLandsCloserWithEachAttemptOnTheSameData() {
        EpisodeFunction f = ArmStudies.comparison(null).function();
        double previous = Double.POSITIVE_INFINITY;
        for (Cell c : grid().cells()) {
            if (c.get(ArmAxes.METHOD) == AnswerMethods.CLOSED_LOOP) {
                double error = 0;
                for (int e = 0; e < 2; e++) {
                    error += f.run(c, SEEDS.seed(c, e)).get(ComparisonEpisode.MEAN_ERROR);
                }
                assertTrue(error < previous, c + ": " + error + " after " + previous);
                previous = error;
            }
        }
    }

    @Test
    void learnerIsTheNameOfThePapersExploitationAndUnknownNamesAreRefused() {
        assertEquals(AnswerMethods.LEARNER_BEST_NEIGHBORHOOD, AnswerMethods.builtIn().named("learner"));
        assertEquals(AnswerMethods.CLOSED_LOOP, AnswerMethods.builtIn().named("closed-loop"));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> AnswerMethods.builtIn().named("x"));
        assertTrue(e.getMessage().contains("jacobian"), e.getMessage());
    }
}
