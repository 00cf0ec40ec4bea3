package io.github.cnl.studies;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.EpisodeFunction;
import io.github.cnl.experiment.Grid;
import io.github.cnl.experiment.Measures;
import io.github.cnl.experiment.SeedPlan;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The Jacobian exploitation and the closed loop of the 3-D arm in the sweep and the comparison. */
class SpatialReachingStudiesTest {

    private static final SeedPlan SEEDS = new SeedPlan(9_431, 2);

    private static Cell sweepCell(int attempts) {
        return ArmStudies.sweepGrid().value(ArmAxes.TASK, ArmTaskKind.SPATIAL).value(ArmAxes.JOINTS, 4)
                .value(ArmAxes.TRAIN, 300).value(ArmAxes.EXPLOIT, 30).value(ArmAxes.EXPLOITATION, AnswerMethods.JACOBIAN_EXPLOITATION)
                .value(ArmAxes.ATTEMPTS, attempts).build().cells().get(0);
    }

    @Test
    void theSweep_runsTheClosedLoopOfTheSpatialArm_closerWithMoreAttempts_theSameOnTheSameSeed() {
        EpisodeFunction sweep = ArmStudies.sweep().function();
        double open = 0;
        double closed = 0;
        for (int e = 0; e < 2; e++) {
            Cell one = sweepCell(1);
            Cell three = sweepCell(3);
            sweep.check(three);
            open += sweep.run(one, SEEDS.seed(one, e)).get("mean_error");
            closed += sweep.run(three, SEEDS.seed(three, e)).get("mean_error");
        }
        assertTrue(closed < open, "closed loop " + closed + " vs open loop " + open);
        Cell c = sweepCell(2);
        Measures m = sweep.run(c, SEEDS.seed(c, 0));
        assertEquals(m.get("mean_error"), sweep.run(c, SEEDS.seed(c, 0)).get("mean_error"));
        assertTrue(m.get("contexts") > 0, "the inverse learner's counts are reported");
    }

    @Test
    void theComparison_answersTheSpatialArmThroughJacobians_betterThanTheNearestStart() {
        Grid grid = ArmStudies.comparisonGrid().value(ArmAxes.TASK, ArmTaskKind.SPATIAL)
                .values(ArmAxes.JOINTS, List.of(3)).value(ArmAxes.TRAIN, 300).value(ArmAxes.EXPLOIT, 30)
                .values(ArmAxes.METHOD, List.of(AnswerMethods.NEAREST_NEIGHBOUR, AnswerMethods.JACOBIAN,
                        AnswerMethods.CLOSED_LOOP))
                .values(ArmAxes.ATTEMPTS, List.of(0, 1, 3)).build();
        EpisodeFunction f = ArmStudies.comparison(null).function();
        double nearest = 0;
        double jacobian = 0;
        double[] closed = new double[4];
        for (Cell c : grid.cells()) {
            f.check(c);
            double error = 0;
            for (int e = 0; e < 2; e++) {
                error += f.run(c, SEEDS.seed(c, e)).get(ComparisonEpisode.MEAN_ERROR);
            }
            AnswerMethod method = c.get(ArmAxes.METHOD);
            if (method == AnswerMethods.NEAREST_NEIGHBOUR) {
                nearest = error;
            } else if (method == AnswerMethods.JACOBIAN) {
                jacobian = error;
            } else {
                closed[c.get(ArmAxes.ATTEMPTS)] = error;
            }
        }
        assertTrue(jacobian < nearest, "jacobian " + jacobian + " vs nearest neighbour " + nearest);
        assertTrue(closed[1] < nearest, "1 attempt " + closed[1] + " vs nearest neighbour " + nearest);
        assertTrue(closed[3] < closed[1], "3 attempts " + closed[3] + " vs 1 " + closed[1]);
    }
}
