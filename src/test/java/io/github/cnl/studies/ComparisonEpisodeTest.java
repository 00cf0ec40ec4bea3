package io.github.cnl.studies;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.experiment.Cell;
import io.github.cnl.experiment.Measures;
import io.github.cnl.tasks.arm.GoalSampling;
import io.github.cnl.tasks.arm.InverseModel;
import io.github.cnl.tasks.arm.NearestNeighborInverseModel;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import io.github.cnl.tasks.arm.TrainingSet;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class ComparisonEpisodeTest {

    private final PlanarArm arm = PlanarArm.equalSegments(3, 50);

    @Test
    void goals_areTheGoalStreamOfTheSeed() {
        ComparisonEpisode e = ComparisonEpisode.create(arm, 31, 40, 25, GoalSampling.RADIUS);
        SeededRandom rng = new SeededRandom(SeededRandom.derive(31, 2));
        List<Point2> expected = new ArrayList<>();
        for (int i = 0; i < 25; i++) {
            expected.add(arm.reachableZone().sample(GoalSampling.RADIUS, rng));
        }
        assertEquals(expected, e.goals());
        assertEquals(TrainingSet.forEpisode(arm, 40, 31), e.training());
        assertEquals(arm, e.arm());
    }

    @Test
    void sameSeed_sameData_otherSeed_otherData() {
        ComparisonEpisode a = ComparisonEpisode.create(arm, 8, 30, 10, GoalSampling.AREA);
        ComparisonEpisode b = ComparisonEpisode.create(arm, 8, 30, 10, GoalSampling.AREA);
        ComparisonEpisode c = ComparisonEpisode.create(arm, 9, 30, 10, GoalSampling.AREA);
        assertEquals(a, b);
        assertNotEquals(a.training(), c.training());
        assertNotEquals(a.goals(), c.goals());
    }

    @Test
    void of_readsTheArmAndTheProtocolFromTheCell() {
        Cell cell = ArmStudies.comparisonGrid().value(ArmAxes.JOINTS, 3).value(ArmAxes.TRAIN, 30)
                .value(ArmAxes.EXPLOIT, 10).value(ArmAxes.GOALS, GoalSampling.RADIUS)
                .value(ArmAxes.METHOD, AnswerMethods.NEAREST_NEIGHBOUR).build().cells().get(0);
        assertEquals(ComparisonEpisode.create(arm, 8, 30, 10, GoalSampling.RADIUS), ComparisonEpisode.of(cell, 8));
    }

    @Test
    void evaluate_goalsOnTrainingEndPoints_nearestNeighbourScoresZero() {
        TrainingSet data = TrainingSet.forEpisode(arm, 50, 4);
        Measures m = new ComparisonEpisode(4, data, data.endPoints()).evaluate(new NearestNeighborInverseModel());
        assertEquals(0.0, m.get("mean_error"));
        assertEquals(0.0, m.get("std_error"));
        assertEquals(List.of("mean_error", "median_error", "std_error", "p95_error", "solved_1mm", "solved_5mm",
                "median_error_m", "p95_error_m", "train_s", "query_ms"),
                List.copyOf(m.values().keySet()));
    }

    @Test
    void evaluate_answerOfTheWrongLength_throws() {
        ComparisonEpisode e = ComparisonEpisode.create(arm, 1, 10, 3, GoalSampling.AREA);
        InverseModel broken = new InverseModel() {
            @Override
            public String name() {
                return "broken";
            }

            @Override
            public void train(TrainingSet data) {
            }

            @Override
            public double[] solve(Point2 goal) {
                return new double[2];
            }
        };
        assertEquals("broken must answer 3 angles, got 2",
                assertThrows(IllegalStateException.class, () -> e.evaluate(broken)).getMessage());
    }

    @Test
    void badInput_throws() {
        TrainingSet data = TrainingSet.forEpisode(arm, 5, 1);
        assertEquals("goals must hold >= 1 goal, got 0", assertThrows(IllegalArgumentException.class,
                () -> new ComparisonEpisode(1, data, List.of())).getMessage());
        assertEquals("goalCount must be >= 1, got 0", assertThrows(IllegalArgumentException.class,
                () -> ComparisonEpisode.create(arm, 1, 5, 0, GoalSampling.AREA)).getMessage());
    }
}
