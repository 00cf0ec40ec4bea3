package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.studies.AnswerMethods;
import io.github.cnl.studies.ArmAxes;
import io.github.cnl.studies.ArmStudies;
import io.github.cnl.studies.ArmTaskKind;
import io.github.cnl.studies.LearningEpisode;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.arm.GoalSampling;
import io.github.cnl.tasks.arm.SpatialArm;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The task axis: planar by default and out of the seed, spatial runs the 3-D arm through the same engine. */
class TaskAxisTest {

    private static final SeedPlan SEEDS = new SeedPlan(11, 3);

    private static Cell cell(ArmTaskKind task, int joints) {
        return ArmStudies.sweepGrid().value(ArmAxes.JOINTS, joints).value(ArmAxes.TRAIN, 60).value(ArmAxes.EXPLOIT, 15)
                .value(ArmAxes.TASK, task).build().cells().get(0);
    }

    @Test
    void thePlanarDefaultLeavesEverySeedAsWithoutTheAxis() {
        Schema without = new Schema("sweep", "episodes.csv", ArmStudies.sweepSchema().columns(), List.of(),
                ArmStudies.SWEEP_METRICS);
        Cell old = Grid.builder(without).value(ArmAxes.JOINTS, 6).build().cells().get(0);
        Cell withTask = ArmStudies.sweepGrid().value(ArmAxes.JOINTS, 6).build().cells().get(0);
        for (int e = 0; e < 3; e++) {
            assertEquals(SEEDS.seed(old, e), SEEDS.seed(withTask, e), "episode " + e);
        }
        assertEquals(ArmTaskKind.PLANAR, withTask.get(ArmAxes.TASK));
    }

    @Test
    void theSpatialTaskEntersTheSeed() {
        assertNotEquals(SEEDS.seed(cell(ArmTaskKind.PLANAR, 4), 0), SEEDS.seed(cell(ArmTaskKind.SPATIAL, 4), 0));
    }

    @Test
    void aSpatialCellIsTheSpatialArmsEpisode() {
        Cell c = cell(ArmTaskKind.SPATIAL, 4);
        long seed = SEEDS.seed(c, 1);
        ArmTask task = (ArmTask) ArmStudies.episode(c, seed).task();
        assertTrue(task.arm() instanceof SpatialArm);
        assertEquals(4 + 2, ArmStudies.episode(c, seed).learner().perceptions());
        Measures m = ArmStudies.sweep().function().run(c, seed);
        assertEquals(ArmStudies.episode(c, seed).run().meanError(), m.get("mean_error"));
    }

    @Test
    void aPlanarCellRunsAsBefore() {
        Cell c = cell(ArmTaskKind.PLANAR, 3);
        long seed = SEEDS.seed(c, 0);
        Measures m = ArmStudies.sweep().function().run(c, seed);
        assertEquals(LearningEpisode.run(ArmStudies.parameters(c, seed)).meanError(),
                m.get("mean_error"));
    }

    @Test
    void spatialArmsBelowThreeJointsAndRadiusGoalsAreRefusedBeforeAnyRun() {
        EpisodeFunction sweep = ArmStudies.sweep().function();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> sweep.check(cell(ArmTaskKind.SPATIAL, 2)));
        assertTrue(e.getMessage().contains("joints must be in [3, 30]"), e.getMessage());
        Cell radius = ArmStudies.sweepGrid().value(ArmAxes.JOINTS, 4).value(ArmAxes.GOALS, GoalSampling.RADIUS)
                .value(ArmAxes.TASK, ArmTaskKind.SPATIAL).build().cells().get(0);
        assertThrows(IllegalArgumentException.class, () -> sweep.check(radius));
        Cell compare = ArmStudies.comparisonGrid().values(ArmAxes.JOINTS, List.of(2))
                .value(ArmAxes.TASK, ArmTaskKind.SPATIAL).build().cells().get(0);
        assertThrows(IllegalArgumentException.class, () -> ArmStudies.comparison(null).function().check(compare));
    }

    @Test
    void aSpatialComparisonRunsEveryMethodOnTheSweepsPosturesAndGoals() {
        Grid grid = ArmStudies.comparisonGrid().values(ArmAxes.JOINTS, List.of(4)).value(ArmAxes.TRAIN, 300)
                .value(ArmAxes.EXPLOIT, 30).value(ArmAxes.TASK, ArmTaskKind.SPATIAL).build();
        EpisodeFunction f = ArmStudies.comparison(null).function();
        java.util.Map<io.github.cnl.studies.AnswerMethod, Double> error = new java.util.HashMap<>();
        for (Cell c : grid.cells()) {
            error.put(c.get(ArmAxes.METHOD), f.run(c, SEEDS.seed(c, 0)).get("mean_error"));
        }
        assertTrue(error.get(AnswerMethods.DAMPED_LEAST_SQUARES) < error.get(AnswerMethods.NEAREST_NEIGHBOUR) / 10,
                error.toString());
        Cell learner = grid.cells().stream().filter(c -> c.get(ArmAxes.METHOD)
                == AnswerMethods.LEARNER_WITHOUT_COOPERATION).findFirst().orElseThrow();
        Cell sweepCell = ArmStudies.sweepGrid().value(ArmAxes.JOINTS, 4).value(ArmAxes.TRAIN, 300)
                .value(ArmAxes.EXPLOIT, 30).value(ArmAxes.TASK, ArmTaskKind.SPATIAL).build().cells().get(0);
        assertEquals(SEEDS.seed(sweepCell, 0), SEEDS.seed(learner, 0));
        assertEquals(ArmStudies.episode(sweepCell, SEEDS.seed(sweepCell, 0)).run().meanError(),
                error.get(AnswerMethods.LEARNER_WITHOUT_COOPERATION));
    }
}
