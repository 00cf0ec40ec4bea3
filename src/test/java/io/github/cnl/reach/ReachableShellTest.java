package io.github.cnl.reach;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.tasks.arm.PlanarArm;
import org.junit.jupiter.api.Test;

class ReachableShellTest {

    @Test
    void ofAPlanarArm_isItsZone() {
        ReachableShell disk = ReachableShell.of(PlanarArm.equalSegments(3));
        assertEquals(2, disk.dimension());
        assertEquals(0, disk.innerRadius());
        assertEquals(100, disk.diameter());
        ReachableShell annulus = ReachableShell.of(new PlanarArm(new double[] {30, 10}));
        assertEquals(20, annulus.innerRadius());
        assertEquals(40, annulus.outerRadius());
    }

    @Test
    void nearest_isThePointInside_andTheRadialProjectionOutside() {
        ReachableShell shell = new ReachableShell(3, 10, 50);
        assertTrue(shell.contains(new double[] {0, 30, 0}));
        assertArrayEquals(new double[] {0, 30, 0}, shell.nearest(new double[] {0, 30, 0}));
        assertFalse(shell.contains(new double[] {0, 0, 80}));
        assertArrayEquals(new double[] {0, 0, 50}, shell.nearest(new double[] {0, 0, 80}), 1e-12);
        assertArrayEquals(new double[] {6, 8, 0}, shell.nearest(new double[] {3, 4, 0}), 1e-12);
        assertArrayEquals(new double[] {10, 0, 0}, shell.nearest(new double[] {0, 0, 0}));
        assertTrue(shell.contains(new double[] {50 * (1 + 1e-13), 0, 0}));
    }

    @Test
    void badInput_namesTheArgument() {
        assertThrows(IllegalArgumentException.class, () -> new ReachableShell(0, 0, 1));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new ReachableShell(2, 3, 2));
        assertTrue(e.getMessage().contains("innerRadius must be in [0, outerRadius = 2.0]"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> new ReachableShell(2, 0, 1).nearest(new double[] {1}));
        assertTrue(e.getMessage().contains("point must hold 2 values"), e.getMessage());
    }
}
