package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.Exploitation;
import io.github.cnl.core.SeededRandom;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;

class InverseKinematicsTaskTest {

    private final PlanarArm arm = PlanarArm.equalSegments(3, 30);
    private final InverseKinematicsTask task = new InverseKinematicsTask(arm);

    @Test
    void defaultUnit_isCentiradian() {
        assertEquals(AngleUnit.CENTIRADIAN, task.unit());
        assertEquals(arm, task.arm());
    }

    @Test
    void perceptions_countJointsPlusOne() {
        assertEquals(4, task.perceptions());
        assertEquals(31, new InverseKinematicsTask(PlanarArm.equalSegments(30)).perceptions());
    }

    @Test
    void perceptions_areTheEndEffectorThenAllButTheLastAngle() {
        double[] posture = {0, Math.PI / 2, Math.PI / 2};
        double[] p = task.perceptions(posture);
        assertEquals(4, p.length);
        assertEquals(0, p[0], 1e-12);
        assertEquals(10, p[1], 1e-12);
        assertEquals(0, p[2]);
        assertEquals(100 * Math.PI / 2, p[3], 1e-12);
        assertEquals(100 * Math.PI / 2, task.oracle(posture), 1e-12);
    }

    @Test
    void anglesAreWrappedBeforeConversion() {
        double[] posture = {5.0, -4.0, Math.PI};
        double[] p = task.perceptions(posture);
        assertEquals(100 * (5.0 - Angles.TWO_PI), p[2], 1e-12);
        assertEquals(100 * (-4.0 + Angles.TWO_PI), p[3], 1e-12);
        assertEquals(-100 * Math.PI, task.oracle(posture), 1e-12);
    }

    @Test
    void radianUnit_leavesWrappedRadians() {
        InverseKinematicsTask rad = new InverseKinematicsTask(arm, AngleUnit.RADIAN);
        double[] p = rad.perceptions(new double[] {0.5, 7.0, -0.25});
        assertEquals(0.5, p[2]);
        assertEquals(7.0 - Angles.TWO_PI, p[3], 1e-15);
        assertEquals(-0.25, rad.oracle(new double[] {0.5, 7.0, -0.25}));
    }

    @Property(seed = "4217")
    void roundTrip_givesBackTheWrappedPosture(@ForAll @IntRange(min = 2, max = 30) int joints,
            @ForAll long seed) {
        PlanarArm a = PlanarArm.equalSegments(joints);
        InverseKinematicsTask t = new InverseKinematicsTask(a);
        double[] posture = new Exploration(joints, 3.0, new SeededRandom(seed)).nextPosture();
        double[] perceptions = t.perceptions(posture);
        Exploitation answer = new Exploitation(perceptions, t.oracle(posture), 1);
        double[] back = t.posture(answer);
        assertEquals(joints, back.length);
        for (int k = 0; k < joints; k++) {
            assertEquals(Angles.wrap(posture[k]), back[k], 1e-12, "angle " + k);
        }
        Point2 reached = a.endEffector(back);
        assertEquals(perceptions[0], reached.x(), 1e-9);
        assertEquals(perceptions[1], reached.y(), 1e-9);
    }

    @Test
    void posture_isNotWrapped() {
        double[] back = task.posture(new double[] {0, 0, 700, -10}, 400);
        assertArrayEquals(new double[] {7, -0.1, 4}, back, 1e-12);
    }

    @Test
    void goal_isTheSubPerceptionsAtTheGoalIndices() {
        assertArrayEquals(new double[] {1.5, -2}, task.goal(new Point2(1.5, -2)));
        int[] copy = InverseKinematicsTask.goalIndices();
        assertArrayEquals(new int[] {0, 1}, copy);
        copy[0] = 7;
        assertArrayEquals(new int[] {0, 1}, InverseKinematicsTask.goalIndices(), "a fresh array each time");
    }

    @Test
    void oneJointArm_isRejected() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new InverseKinematicsTask(PlanarArm.equalSegments(1)));
        assertTrue(e.getMessage().startsWith("arm must have >= 2 joints"), e.getMessage());
    }

    @Test
    void wrongPostureLength_throwsNamingPosture() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> task.perceptions(new double[2]));
        assertEquals("posture must hold 3 angles, got 2", e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> task.oracle(new double[4]));
    }

    @Test
    void nonFinitePosture_throwsNamingTheAngle() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> task.oracle(new double[] {0, Double.NaN, 0}));
        assertTrue(e.getMessage().startsWith("posture[1]"), e.getMessage());
    }

    @Test
    void answerOfTheWrongSize_throws() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> task.posture(new Exploitation(new double[3], 0, 1)));
        assertTrue(e.getMessage().startsWith("perceptions must hold 4"), e.getMessage());
    }

    @Test
    void nonFiniteAnswer_throws() {
        assertThrows(IllegalArgumentException.class,
                () -> task.posture(new Exploitation(new double[] {0, 0, 1, 2}, Double.NaN, 1)));
        assertThrows(IllegalArgumentException.class,
                () -> task.posture(new Exploitation(new double[] {0, 0, Double.NaN, 2}, 0, 1)));
    }

    @Test
    void nullArguments_throw() {
        assertThrows(NullPointerException.class, () -> new InverseKinematicsTask(null));
        assertThrows(NullPointerException.class, () -> new InverseKinematicsTask(arm, null));
        assertThrows(NullPointerException.class, () -> task.posture((Exploitation) null));
        assertThrows(NullPointerException.class, () -> task.perceptions(null));
    }
}
