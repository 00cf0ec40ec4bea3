package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.cnl.core.SeededRandom;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class ComparisonExperienceTest {

    private final PlanarArm arm = PlanarArm.equalSegments(3, 50);

    @Test
    void goals_areTheGoalStreamOfTheSeed() {
        ComparisonExperience e = ComparisonExperience.create(arm, 2, 31, 40, 25, GoalSampling.RADIUS);
        SeededRandom rng = new SeededRandom(SeededRandom.derive(31, 2));
        List<Point2> expected = new ArrayList<>();
        for (int i = 0; i < 25; i++) {
            expected.add(arm.reachableZone().sample(GoalSampling.RADIUS, rng));
        }
        assertEquals(expected, e.goals());
        assertEquals(TrainingSet.forExperience(arm, 40, 31), e.training());
        assertEquals(2, e.episode());
        assertEquals(arm, e.arm());
    }

    @Test
    void sameSeed_sameData_otherSeed_otherData() {
        ComparisonExperience a = ComparisonExperience.create(arm, 0, 8, 30, 10, GoalSampling.AREA);
        ComparisonExperience b = ComparisonExperience.create(arm, 0, 8, 30, 10, GoalSampling.AREA);
        ComparisonExperience c = ComparisonExperience.create(arm, 0, 9, 30, 10, GoalSampling.AREA);
        assertEquals(a, b);
        assertNotEquals(a.training(), c.training());
        assertNotEquals(a.goals(), c.goals());
    }

    @Test
    void evaluate_goalsOnTrainingEndPoints_nearestNeighbourScoresZero() {
        TrainingSet data = TrainingSet.forExperience(arm, 50, 4);
        ComparisonExperience e = new ComparisonExperience(0, 4, data, data.endPoints());
        ComparisonResult r = e.evaluate(ComparisonMethod.nearestNeighbor());
        assertEquals(0.0, r.meanError());
        assertEquals(0.0, r.stdError());
        assertEquals(3, r.joints());
        assertEquals(4, r.seed());
    }

    @Test
    void evaluate_answerOfTheWrongLength_throws() {
        ComparisonExperience e = ComparisonExperience.create(arm, 0, 1, 10, 3, GoalSampling.AREA);
        ComparisonMethod broken = new ComparisonMethod("broken", (a, s) -> new InverseModel() {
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
        });
        assertEquals("broken must answer 3 angles, got 2",
                assertThrows(IllegalStateException.class, () -> e.evaluate(broken)).getMessage());
    }

    @Test
    void badInput_throws() {
        TrainingSet data = TrainingSet.forExperience(arm, 5, 1);
        assertEquals("goals must hold >= 1 goal, got 0", assertThrows(IllegalArgumentException.class,
                () -> new ComparisonExperience(0, 1, data, List.of())).getMessage());
        assertEquals("episode must be >= 0, got -1", assertThrows(IllegalArgumentException.class,
                () -> new ComparisonExperience(-1, 1, data, data.endPoints())).getMessage());
        assertEquals("goalCount must be >= 1, got 0", assertThrows(IllegalArgumentException.class,
                () -> ComparisonExperience.create(arm, 0, 1, 5, 0, GoalSampling.AREA)).getMessage());
    }
}
