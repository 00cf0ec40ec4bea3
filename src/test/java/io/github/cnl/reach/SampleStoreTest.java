package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class SampleStoreTest {

    @Test
    void learn_keepsTheSituationsAsGiven_inOrder() {
        SampleStore s = new SampleStore(2, 2);
        for (int i = 0; i < 100; i++) {
            s.learn(new double[] {i, -i}, new double[] {0.5 * i, 2});
        }
        assertEquals(100, s.size());
        assertArrayEquals(new double[] {70, -70}, s.posture(70));
        assertArrayEquals(new double[] {35, 2}, s.position(70));
    }

    @Test
    void nearestPositions_nearestFirst_earlierOnATie() {
        SampleStore s = new SampleStore(1, 2);
        s.learn(new double[] {0}, new double[] {3, 0});
        s.learn(new double[] {0}, new double[] {1, 0});
        s.learn(new double[] {0}, new double[] {-1, 0});
        s.learn(new double[] {0}, new double[] {5, 5});
        assertArrayEquals(new int[] {1, 2, 0}, s.nearestPositions(new double[] {0, 0}, 3));
        assertArrayEquals(new int[] {1, 2, 0, 3}, s.nearestPositions(new double[] {0, 0}, 10));
    }

    @Test
    void nearestPostures_seesNeighboursAcrossTheSeamAtPi() {
        SampleStore s = new SampleStore(2, 2);
        s.learn(new double[] {Math.PI - 0.05, 0}, new double[] {0, 0});
        s.learn(new double[] {0.5, 0}, new double[] {0, 0});
        s.learn(new double[] {-Math.PI + 0.02 + 2 * Math.PI * 3, 0}, new double[] {0, 0});
        NearestSelection sel = new NearestSelection(2);
        sel.reset(2);
        s.nearestPostures(JointSpace.wrapped(new double[] {-Math.PI + 0.01, 0}), sel);
        assertEquals(2, sel.index(0));
        assertEquals(0, sel.index(1));
        assertEquals(0.06 * 0.06, sel.distance(1), 1e-12);
    }

    @Test
    void badInput_isRefused_andNothingIsStored() {
        SampleStore s = new SampleStore(3, 2);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> s.learn(new double[] {0, 0}, new double[] {0, 0}));
        assertTrue(e.getMessage().contains("posture must hold 3 values"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class,
                () -> s.learn(new double[] {0, 0, 0}, new double[] {0, Double.NaN}));
        assertTrue(e.getMessage().contains("position[1] must be finite"), e.getMessage());
        assertEquals(0, s.size());
        assertThrows(IllegalStateException.class, () -> s.nearestPositions(new double[] {0, 0}, 1));
        s.learn(new double[] {0, 0, 0}, new double[] {1, 1});
        e = assertThrows(IllegalArgumentException.class, () -> s.nearestPositions(new double[] {0, 0}, 0));
        assertTrue(e.getMessage().contains("k must be >= 1"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new SampleStore(0, 2));
    }
}
