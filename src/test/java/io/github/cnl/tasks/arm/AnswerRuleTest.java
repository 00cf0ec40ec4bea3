package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.ContextSnapshot;
import io.github.cnl.core.Exploitation;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The original implementation's answer on the arm: its decoding of θn and its choice of context. */
class AnswerRuleTest {

    private static final double[] CENTRES = {3, 4, 10, 20};

    private static double decodedLastAngle(InverseKinematicsTask task, double prediction) {
        double[] posture = task.postureAsOriginal(new Exploitation(CENTRES, prediction, 0));
        assertArrayEquals(task.posture(CENTRES, 0), withLast(posture, 0), "the other angles are not decoded");
        return posture[posture.length - 1];
    }

    private static double[] withLast(double[] posture, double value) {
        double[] p = posture.clone();
        p[p.length - 1] = value;
        return p;
    }

    @Test
    void centiradians_aPredictionOutsideMinusPiToPi_isDecodedToPi() {
        InverseKinematicsTask task = new InverseKinematicsTask(PlanarArm.equalSegments(3, 30));
        assertEquals(Math.PI, decodedLastAngle(task, 320));
        assertEquals(Math.PI, decodedLastAngle(task, -320));
        assertEquals(Math.PI, decodedLastAngle(task, 1e6));
        assertEquals(3.0, decodedLastAngle(task, 300));
        assertEquals(-3.14, decodedLastAngle(task, -314));
        assertEquals(0.5, decodedLastAngle(task, 50));
    }

    @Test
    void radians_theIntervalIsClosedBelowAndOpenAbove() {
        InverseKinematicsTask task = new InverseKinematicsTask(PlanarArm.equalSegments(3, 30), AngleUnit.RADIAN);
        assertEquals(-Math.PI, decodedLastAngle(task, -Math.PI));
        assertEquals(Math.PI, decodedLastAngle(task, Math.nextDown(-Math.PI)));
        assertEquals(Math.nextDown(Math.PI), decodedLastAngle(task, Math.nextDown(Math.PI)));
        assertEquals(Math.PI, decodedLastAngle(task, Math.PI));
        assertEquals(Math.PI, decodedLastAngle(task, 4));
    }

    @Test
    void thePapersDecoding_keepsAnOutOfRangePrediction() {
        InverseKinematicsTask task = new InverseKinematicsTask(PlanarArm.equalSegments(3, 30));
        double[] posture = task.posture(new Exploitation(CENTRES, 320, 0));
        assertEquals(3.2, posture[2]);
    }

    @Test
    void nonFinite_refusedAsByThePapersDecoding() {
        InverseKinematicsTask task = new InverseKinematicsTask(PlanarArm.equalSegments(3, 30));
        assertThrows(IllegalArgumentException.class,
                () -> task.postureAsOriginal(new Exploitation(CENTRES, Double.NaN, 0)));
        assertThrows(IllegalArgumentException.class,
                () -> task.postureAsOriginal(new Exploitation(new double[] {1, 2, 3}, 0, 0)));
    }

    /**
     * A 4-joint learner at ρ 3 %, trained on 300 postures; every goal's answer is worked out again from
     * the learner's snapshot: among the contexts valid on the goal's (x, y), the one whose centre is
     * nearest, over every perception scaled by its span, to the goal completed with the LAST training
     * posture's angles; its centres then give θ1..θ3.
     */
    @Test
    void original_answersFromTheValidContextNearestToTheGoalAndTheLastPostureAngles() {
        PlanarArm arm = PlanarArm.equalSegments(4, 50);
        InverseKinematicsTask task = new InverseKinematicsTask(arm);
        LearnerInverseModel.Parameters parameters = new LearnerInverseModel.Parameters(0.03, 0, 1, 0.1, 17);
        LearnerInverseModel original = new LearnerInverseModel("original", arm, parameters, AnswerRule.ORIGINAL);
        LearnerInverseModel paper = new LearnerInverseModel("paper", arm, parameters);
        TrainingSet data = TrainingSet.forEpisode(arm, 300, 23);
        original.train(data);
        paper.train(data);
        assertEquals(AnswerRule.ORIGINAL, original.rule());
        assertEquals(AnswerRule.PAPER, paper.rule());
        assertEquals(paper.snapshot(), original.snapshot(), "the rule changes the answers only");

        int n = task.perceptions();
        double[] min = new double[n];
        double[] max = new double[n];
        java.util.Arrays.fill(min, Double.POSITIVE_INFINITY);
        java.util.Arrays.fill(max, Double.NEGATIVE_INFINITY);
        for (int i = 0; i < data.size(); i++) {
            double[] p = task.perceptions(data.posture(i));
            for (int k = 0; k < n; k++) {
                min[k] = Math.min(min[k], p[k]);
                max[k] = Math.max(max[k], p[k]);
            }
        }
        double[] stale = task.perceptions(data.posture(data.size() - 1));
        List<ContextSnapshot> contexts = original.snapshot().contexts();
        ReachableZone zone = arm.reachableZone();
        SeededGoals goals = new SeededGoals(zone, 31);
        int checked = 0;
        int differ = 0;
        for (int g = 0; g < 200; g++) {
            Point2 goal = goals.next();
            double[] q = stale.clone();
            q[0] = goal.x();
            q[1] = goal.y();
            ContextSnapshot best = null;
            double bestDistance = 0;
            for (ContextSnapshot c : contexts) {
                if (c.start(0) > q[0] || c.end(0) < q[0] || c.start(1) > q[1] || c.end(1) < q[1]) {
                    continue;
                }
                double d = 0;
                for (int k = 0; k < n; k++) {
                    double gap = (q[k] - c.center(k)) / (max[k] - min[k]);
                    d += gap * gap;
                }
                if (best == null || d < bestDistance) {
                    best = c;
                    bestDistance = d;
                }
            }
            double[] answered = original.solve(goal);
            double[] byPaper = paper.solve(goal);
            if (best == null) {
                assertArrayEquals(byPaper, answered, "no valid context: the paper's fallback");
                continue;
            }
            checked++;
            double[] completed = q.clone();
            for (int k = 2; k < n; k++) {
                completed[k] = best.center(k);
            }
            double theta = InverseKinematicsTask.originalAngle(AngleUnit.CENTIRADIAN.toRadians(best.predict(completed)));
            assertArrayEquals(withLast(task.posture(completed, 0), theta), answered, 1e-12, "goal " + g);
            if (!java.util.Arrays.equals(answered, byPaper)) {
                differ++;
            }
        }
        assertTrue(checked > 50, "valid contexts for " + checked + " goals only");
        assertTrue(differ > 10, "the stale angles changed " + differ + " answers only");
    }

    /** Goals drawn uniformly over the area from a seeded stream. */
    private static final class SeededGoals {
        private final ReachableZone zone;
        private final io.github.cnl.core.SeededRandom rng;

        SeededGoals(ReachableZone zone, long seed) {
            this.zone = zone;
            this.rng = new io.github.cnl.core.SeededRandom(seed);
        }

        Point2 next() {
            return zone.sample(GoalSampling.AREA, rng);
        }
    }
}
