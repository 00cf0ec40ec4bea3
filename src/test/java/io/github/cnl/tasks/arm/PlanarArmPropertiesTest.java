package io.github.cnl.tasks.arm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

/** Invariants of the planar arm's kinematics over random postures. */
class PlanarArmPropertiesTest {

    @Property(seed = "3885")
    void jointPositions_lastPointIsTheEndEffector_andSegmentsKeepTheirLengths(@ForAll("postures") double[] angles) {
        double[] lengths = new double[angles.length];
        for (int k = 0; k < lengths.length; k++) {
            lengths[k] = 1 + k % 3;
        }
        PlanarArm arm = new PlanarArm(lengths);
        double[] xs = new double[angles.length + 1];
        double[] ys = new double[angles.length + 1];
        arm.jointPositions(angles, xs, ys);
        Point2 end = arm.endEffector(angles);
        assertEquals(0, xs[0]);
        assertEquals(0, ys[0]);
        assertEquals(end.x(), xs[angles.length], 1e-12);
        assertEquals(end.y(), ys[angles.length], 1e-12);
        for (int k = 0; k < lengths.length; k++) {
            assertEquals(lengths[k], Math.hypot(xs[k + 1] - xs[k], ys[k + 1] - ys[k]), 1e-9);
        }
    }

    @Property(seed = "3922")
    void endEffector_ofWrappedAngles_equalsThatOfRawAngles(@ForAll("postures") double[] angles) {
        PlanarArm arm = PlanarArm.equalSegments(angles.length);
        double[] wrapped = new double[angles.length];
        for (int k = 0; k < angles.length; k++) {
            wrapped[k] = Angles.wrap(angles[k]);
        }
        Point2 raw = arm.endEffector(angles);
        Point2 w = arm.endEffector(wrapped);
        assertEquals(raw.x(), w.x(), 1e-9);
        assertEquals(raw.y(), w.y(), 1e-9);
    }

    @Property(seed = "3959")
    void endEffector_staysInTheReachableZone(@ForAll("postures") double[] angles) {
        PlanarArm arm = PlanarArm.equalSegments(angles.length);
        assertTrue(arm.reachableZone().contains(arm.endEffector(angles)));
    }

    @Provide
    Arbitrary<double[]> postures() {
        return Arbitraries.doubles().between(-50, 50).ofScale(12).array(double[].class).ofMinSize(1).ofMaxSize(30);
    }
}
