package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.Exploitation;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.Answer;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.EpisodeOutcome;
import io.github.cnl.tasks.Protocol;
import io.github.cnl.tasks.Query;
import io.github.cnl.tasks.TaskDescription;
import io.github.cnl.tasks.VectorSource;
import java.util.List;
import org.junit.jupiter.api.Test;

class ArmTaskTest {

    @Test
    void planar_mapsPosturesAsTheInverseKinematicsTask() {
        ArmTask task = ArmTask.planar(4);
        InverseKinematicsTask ik = new InverseKinematicsTask(PlanarArm.equalSegments(4, 50));
        VectorSource postures = task.exploration(new SeededRandom(1));
        Exploration same = new Exploration(4, new SeededRandom(1));
        for (int i = 0; i < 50; i++) {
            double[] posture = postures.next();
            assertArrayEquals(same.nextPosture(), posture);
            assertArrayEquals(ik.perceptions(posture), task.perceptions(posture));
            assertArrayEquals(new double[] {ik.oracle(posture)}, task.outputs(posture));
        }
        assertEquals(5, task.perceptions());
        assertEquals(1, task.outputs());
        assertEquals(List.of("x", "y", "theta1", "theta2", "theta3"), task.perceptionNames());
        assertEquals(List.of("theta4"), task.outputNames());
        assertArrayEquals(new int[] {0, 1}, task.goalIndices());
        assertEquals(4, task.sampleLength());
        assertEquals(2, task.goalLength());
    }

    @Test
    void planar_goalsAndErrorAsTheStudy() {
        ArmTask task = ArmTask.planar(3);
        PlanarArm arm = PlanarArm.equalSegments(3, 50);
        ReachableZone zone = arm.reachableZone();
        VectorSource goals = task.goals(new SeededRandom(2));
        SeededRandom rng = new SeededRandom(2);
        for (int i = 0; i < 50; i++) {
            double[] goal = goals.next();
            Point2 expected = zone.sample(GoalSampling.AREA, rng);
            assertArrayEquals(new double[] {expected.x(), expected.y()}, goal);
            assertTrue(task.reachable(goal));
            assertEquals(new Query(new int[] {0, 1}, goal), task.query(goal));
            double[] answerAngles = {0.1 * i, -0.2, 0.5};
            Answer answer = new Answer(new double[] {goal[0], goal[1], 100 * answerAngles[0], 100 * answerAngles[1]},
                    new double[] {100 * answerAngles[2]});
            Exploitation e = new Exploitation(answer.perceptions(), answer.output(0), 0);
            assertEquals(GoalError.normalized(expected, arm.endEffector(new InverseKinematicsTask(arm).posture(e)), zone),
                    task.error(goal, answer));
        }
        assertFalse(task.reachable(new double[] {50.1, 0}));
        assertFalse(task.reachable(new double[] {1, 0, 0}));
        assertFalse(task.reachable(new double[] {Double.NaN, 0}));
    }

    @Test
    void spatial_perceptionsAreTheEndEffectorThenTheWrappedAngles() {
        ArmTask task = ArmTask.spatial(5, 40, AngleUnit.RADIAN);
        SpatialArm arm = new SpatialArm(5, 40);
        double[] posture = {4, -0.3, 0.2, 7, -3.5};
        double[] p = task.perceptions(posture);
        double[] end = arm.position(posture);
        assertArrayEquals(new double[] {end[0], end[1], end[2], Angles.wrap(4), -0.3, 0.2, Angles.wrap(7)}, p);
        assertArrayEquals(new double[] {Angles.wrap(-3.5)}, task.outputs(posture));
        assertEquals(List.of("x", "y", "z", "theta1", "theta2", "theta3", "theta4"), task.perceptionNames());
        assertEquals(List.of("theta5"), task.outputNames());
        assertArrayEquals(new int[] {0, 1, 2}, task.goalIndices());
        assertEquals(3, task.goalLength());
        assertEquals(arm, task.arm());
    }

    @Test
    void spatial_errorIsTheDistanceOverTheDiameter() {
        ArmTask task = ArmTask.spatial(4);
        SpatialArm arm = SpatialArm.of(4);
        double[] posture = {0.3, 0.4, -0.5, 0.6};
        double[] reached = arm.position(posture);
        double[] goal = {reached[0] + 3, reached[1] - 4, reached[2] + 12};
        double[] angles = task.perceptions(posture);
        Answer answer = new Answer(angles, task.outputs(posture));
        assertArrayEquals(posture, task.posture(answer), 1e-15);
        assertEquals(13.0 / 100, task.error(goal, answer), 1e-12);
        assertEquals(0, task.error(reached, answer), 1e-12);
    }

    @Test
    void spatial_goalsLieInTheReachableVolume() {
        ArmTask task = ArmTask.spatial(3);
        VectorSource goals = task.goals(new SeededRandom(3));
        SpatialReach reach = new SpatialReach(3, 50);
        for (int i = 0; i < 200; i++) {
            double[] g = goals.next();
            assertTrue(reach.contains(g));
            assertTrue(task.reachable(g));
        }
        assertFalse(task.reachable(new double[] {0, 0, 0}), "the base is in the hole of a 3-joint arm");
    }

    @Test
    void spatialEpisode_runsThroughTheGenericRunner_farBelowRandomPostures() {
        ArmTask task = ArmTask.spatial(4);
        LearnerConfig config = LearnerConfig.builder().perceptions(task.perceptions()).build();
        Episode e = new Episode(config, task, Protocol.builder().learningCycles(600).exploitationCycles(100).build(), 9);
        EpisodeOutcome o = e.run();
        assertEquals(o.withoutTimes(), e.run().withoutTimes());
        VectorSource goals = task.goals(new SeededRandom(1));
        VectorSource postures = task.exploration(new SeededRandom(2));
        double random = 0;
        for (int i = 0; i < 2000; i++) {
            double[] posture = postures.next();
            random += task.error(goals.next(), new Answer(task.perceptions(posture), task.outputs(posture))) / 2000;
        }
        assertTrue(o.meanError() < random / 4, "learnt " + o.meanError() + " vs random postures " + random);
        assertEquals(600, o.learner().learningCycles());
    }

    @Test
    void theOriginalRule_decodesALastAngleOutOfRangeToPi_isDescribed_andIsThePlanarArmsOnly() {
        ArmTask paper = ArmTask.planar(3);
        assertEquals(paper, paper.withAnswerRule(AnswerRule.PAPER));
        ArmTask original = paper.withAnswerRule(AnswerRule.ORIGINAL);
        assertEquals(AnswerRule.ORIGINAL, original.answerRule());
        assertEquals("original", original.description().get("answerRule"));
        assertFalse(original.equals(paper), "another rule, another task");
        assertEquals(original, ArmTask.fromDescription(original.description()));
        assertEquals(paper, original.withAnswerRule(AnswerRule.PAPER));
        Answer outside = new Answer(new double[] {1, 2, 10, 20}, new double[] {400});
        assertEquals(4.0, paper.posture(outside)[2], 1e-12, "the paper's rule reads the angle as it is");
        assertEquals(Math.PI, original.posture(outside)[2], "the original decodes it to pi");
        Answer inside = new Answer(new double[] {1, 2, 10, 20}, new double[] {30});
        assertArrayEquals(paper.posture(inside), original.posture(inside));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ArmTask.spatial(4).withAnswerRule(AnswerRule.ORIGINAL));
        assertTrue(e.getMessage().contains("planar arm's only"), e.getMessage());
    }

    @Test
    void descriptions_rebuildEqualTasks() {
        ArmTask planar = ArmTask.planar(6, 50, AngleUnit.CENTIRADIAN, GoalSampling.RADIUS);
        assertEquals("task=planar, joints=6, armLength=50, angleUnit=centiradian, goals=radius",
                planar.description().toString());
        assertEquals(planar, ArmTask.fromDescription(planar.description()));
        ArmTask spatial = ArmTask.spatial(10, 12.5, AngleUnit.RADIAN);
        assertEquals("task=spatial, joints=10, armLength=12.5, angleUnit=radian", spatial.description().toString());
        ArmTask rebuilt = ArmTask.fromDescription(spatial.description());
        assertEquals(spatial, rebuilt);
        assertEquals(new SpatialArm(10, 12.5), rebuilt.arm());
        assertEquals(AngleUnit.RADIAN, rebuilt.unit());
        assertEquals(ArmTask.planar(3), ArmTask.fromDescription(TaskDescription.of("task", "planar", "joints", "3")),
                "defaults: L = 50, centiradians, area goals");
    }

    @Test
    void badDescriptions_sayWhichKeyAndWhatIsAccepted() {
        assertEquals("task description (task=planar): missing key \"joints\"", message(TaskDescription.of("task", "planar")));
        assertEquals("task description (task=planar): joints must be in [2, 9999], got 1",
                message(TaskDescription.of("task", "planar", "joints", "1")));
        assertEquals("task description (task=spatial): joints must be in [3, 30], got 31",
                message(TaskDescription.of("task", "spatial", "joints", "31")));
        assertEquals("task description (task=spatial): angleUnit must be one of radian, centiradian, got \"degree\"",
                message(TaskDescription.of("task", "spatial", "joints", "4", "angleUnit", "degree")));
        assertEquals("task description (task=spatial): unknown key goals; the keys of this task are task, joints,"
                + " armLength, angleUnit", message(TaskDescription.of("task", "spatial", "joints", "4", "goals", "area")));
        assertEquals("an arm task is \"planar\" or \"spatial\", got task=table",
                message(TaskDescription.of("task", "table")));
    }

    @Test
    void badArguments_areRefused() {
        assertThrows(IllegalArgumentException.class, () -> ArmTask.planar(1));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> ArmTask.spatial(2)).getMessage()
                .contains("reaches only a surface"));
        ArmTask task = ArmTask.spatial(4);
        assertEquals("posture must hold 4 angles, got 3",
                assertThrows(IllegalArgumentException.class, () -> task.perceptions(new double[3])).getMessage());
        assertEquals("goal must hold 3 coordinates, got 2",
                assertThrows(IllegalArgumentException.class, () -> task.query(new double[2])).getMessage());
        assertEquals("answer must hold 6 perceptions (3 coordinates and n - 1 angles), got 5",
                assertThrows(IllegalArgumentException.class,
                        () -> task.posture(new Answer(new double[5], new double[1]))).getMessage());
        assertEquals("answer output 0 must be finite, got NaN", assertThrows(IllegalArgumentException.class,
                () -> task.posture(new Answer(new double[6], new double[] {Double.NaN}))).getMessage());
    }

    private static String message(TaskDescription d) {
        return assertThrows(IllegalArgumentException.class, () -> ArmTask.fromDescription(d)).getMessage();
    }
}
