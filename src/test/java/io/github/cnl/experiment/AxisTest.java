package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.studies.ArmAxes;
import io.github.cnl.studies.BestNeighborhoods;
import io.github.cnl.tasks.arm.GoalSampling;
import java.util.List;
import org.junit.jupiter.api.Test;

class AxisTest {

    @Test
    void ints_parseRangesCheckEachValueAndFormat() {
        assertEquals(List.of(2, 3, 6, 10, 20, 30), ArmAxes.JOINTS.parseList("2,3,6,10:30:10"));
        assertEquals("joints must be in [2, 9999], got 1",
                assertThrows(IllegalArgumentException.class, () -> ArmAxes.JOINTS.parseList("1,3")).getMessage());
        assertEquals(7, ArmAxes.JOINTS.parse("7"));
        assertEquals("7", ArmAxes.JOINTS.format(7));
        assertThrows(IllegalArgumentException.class, () -> ArmAxes.JOINTS.parse(" 7"));
    }

    @Test
    void doubles_readMinusZeroAsZeroAndRefuseNonFinite() {
        assertEquals(List.of(0.0, 2.0), ArmAxes.NEIGHBORHOOD.parseList("-0,2"));
        assertEquals("0.0", ArmAxes.NEIGHBORHOOD.format(ArmAxes.NEIGHBORHOOD.parse("-0.0")));
        assertEquals("arm_length must be in [1.0E-100, 1.0E100], got Infinity",
                assertThrows(IllegalArgumentException.class, () -> ArmAxes.ARM_LENGTH.check(Double.POSITIVE_INFINITY))
                        .getMessage());
        assertEquals("precision must be in (0, 1], got 2.0",
                assertThrows(IllegalArgumentException.class, () -> ArmAxes.PRECISION.parseList("0.01,2")).getMessage());
    }

    @Test
    void enums_readAnyCaseWriteLowerCase() {
        assertEquals(List.of(GoalSampling.RADIUS, GoalSampling.AREA), ArmAxes.GOALS.parseList("Radius,area"));
        assertEquals("radius", ArmAxes.GOALS.format(GoalSampling.RADIUS));
        assertEquals(GoalSampling.AREA, ArmAxes.GOALS.parse("area"));
        assertThrows(IllegalArgumentException.class, () -> ArmAxes.GOALS.parse("AREA"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> ArmAxes.GOALS.parseList("disk")).getMessage()
                .startsWith("--goals: 'disk' is not one of area, radius"));
    }

    @Test
    void optionAndDescription_comeFromTheName() {
        assertEquals("--arm-length", ArmAxes.ARM_LENGTH.option());
        assertTrue(ArmAxes.JOINTS.description().startsWith("Number of joints, in [2, "), ArmAxes.JOINTS.description());
        Axis<Integer> bare = Axis.ints("extra_axis", 1, true, v -> true, "any");
        assertEquals("extra_axis", bare.description());
        assertEquals("--extra-axis", bare.option());
    }

    @Test
    void seededFlag_onlyTheArmsAxes() {
        assertTrue(ArmAxes.JOINTS.seeded());
        assertTrue(ArmAxes.ARM_LENGTH.seeded());
        for (Axis<?> a : List.of(ArmAxes.PRECISION, ArmAxes.NEIGHBORHOOD, ArmAxes.ERROR_MARGIN, ArmAxes.ENDOGENOUS_WEIGHT,
                ArmAxes.TRAIN, ArmAxes.EXPLOIT, ArmAxes.GOALS, ArmAxes.METHOD, ArmAxes.BEST_NEIGHBORHOOD)) {
            assertFalse(a.seeded(), a.name());
        }
    }

    @Test
    void wholeAxis_readsItsTextAsOneValue() {
        BestNeighborhoods b = ArmAxes.BEST_NEIGHBORHOOD.parseList("3=6,2=4").get(0);
        assertEquals("2=4.0,3=6.0", ArmAxes.BEST_NEIGHBORHOOD.format(b));
        assertEquals(6.0, b.of(3));
        assertEquals(BestNeighborhoods.OTHERWISE, b.of(10));
        assertEquals(BestNeighborhoods.NONE, ArmAxes.BEST_NEIGHBORHOOD.parse(""));
        assertEquals("best_neighborhood: k_N of 2 joints must be finite and >= 0, got -1.0",
                assertThrows(IllegalArgumentException.class, () -> BestNeighborhoods.parse("2=-1")).getMessage());
        assertEquals("best_neighborhood: 'x' is not joints=k_N, e.g. 3=6",
                assertThrows(IllegalArgumentException.class, () -> BestNeighborhoods.parse("2=4,x")).getMessage());
    }

    @Test
    void badDefinitions_throw() {
        assertThrows(IllegalArgumentException.class, () -> Axis.ints("Joints", 3, true, v -> true, "any"));
        assertThrows(IllegalArgumentException.class, () -> Axis.ints("joints", 1, true, v -> v >= 2, ">= 2"));
        assertThrows(IllegalArgumentException.class, () -> ArmAxes.JOINTS.check("3"));
    }
}
