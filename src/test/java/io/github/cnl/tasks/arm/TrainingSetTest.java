package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.cnl.core.SeededRandom;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class TrainingSetTest {

    private final PlanarArm arm = PlanarArm.equalSegments(3, 50);

    @Test
    void constructor_computesEndPointsWithTheArm() {
        double[] a = {0.1, -0.4, 1.2};
        double[] b = {3.0, 0.0, 0.0};
        TrainingSet t = new TrainingSet(arm, List.of(a, b));
        assertEquals(2, t.size());
        assertEquals(3, t.joints());
        assertEquals(arm.endEffector(a), t.endPoint(0));
        assertEquals(arm.endEffector(b), t.endPoint(1));
        assertEquals(List.of(arm.endEffector(a), arm.endEffector(b)), t.endPoints());
        assertArrayEquals(new double[] {t.endPoint(0).x(), t.endPoint(1).x()}, t.endXs());
        assertArrayEquals(new double[] {t.endPoint(0).y(), t.endPoint(1).y()}, t.endYs());
    }

    @Test
    void postures_areCopiedInAndOut() {
        double[] a = {0.1, -0.4, 1.2};
        List<double[]> list = new ArrayList<>();
        list.add(a);
        TrainingSet t = new TrainingSet(arm, list);
        a[0] = 9;
        list.clear();
        assertArrayEquals(new double[] {0.1, -0.4, 1.2}, t.posture(0));
        t.posture(0)[1] = 7;
        t.postures().get(0)[2] = 7;
        assertArrayEquals(new double[] {0.1, -0.4, 1.2}, t.posture(0));
    }

    @Test
    void forEpisode_drawsTheExplorationStreamOne() {
        long seed = 77;
        TrainingSet t = TrainingSet.forEpisode(arm, 50, seed);
        Exploration e = new Exploration(3, new SeededRandom(SeededRandom.derive(seed, 1)));
        for (int i = 0; i < 50; i++) {
            assertArrayEquals(e.nextPosture(), t.posture(i), "posture " + i);
        }
        assertEquals(t, TrainingSet.forEpisode(arm, 50, seed));
        assertEquals(t.hashCode(), TrainingSet.forEpisode(arm, 50, seed).hashCode());
        assertNotEquals(t, TrainingSet.forEpisode(arm, 50, seed + 1));
        assertNotEquals(t, TrainingSet.forEpisode(PlanarArm.equalSegments(3, 60), 50, seed));
    }

    @Test
    void badInput_throwsNamingTheProblem() {
        assertEquals("postures must hold >= 1 posture, got 0",
                assertThrows(IllegalArgumentException.class, () -> new TrainingSet(arm, List.of())).getMessage());
        assertEquals("posture 1 must have 3 angles, got 2", assertThrows(IllegalArgumentException.class,
                () -> new TrainingSet(arm, List.of(new double[3], new double[2]))).getMessage());
        assertEquals("posture 0 angle 2 must be finite, got NaN", assertThrows(IllegalArgumentException.class,
                () -> new TrainingSet(arm, List.<double[]>of(new double[] {0, 0, Double.NaN}))).getMessage());
        assertEquals("size must be >= 1, got 0", assertThrows(IllegalArgumentException.class,
                () -> TrainingSet.forEpisode(arm, 0, 1)).getMessage());
        assertThrows(NullPointerException.class, () -> new TrainingSet(null, List.<double[]>of(new double[3])));
    }
}
