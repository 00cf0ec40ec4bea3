package io.github.cnl.figures;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;

class FigureArgumentsTest {

    @Test
    void positive_keepsAPositiveFiniteNumber_refusesZeroNegativeNaNAndInfinity() {
        assertEquals(2.5, FigureArguments.positive(2.5, "scale"));
        assertEquals(Double.MIN_VALUE, FigureArguments.positive(Double.MIN_VALUE, "scale"));
        for (double bad : new double[] {0, -0.0, -1, Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY}) {
            assertEquals("scale must be finite and > 0, got " + bad, assertThrows(IllegalArgumentException.class,
                    () -> FigureArguments.positive(bad, "scale")).getMessage());
        }
    }

    @Test
    void point_returnsACopy_ofTwoOrThreeFiniteCoordinates() {
        double[] p = {1, 2, 3};
        double[] copy = FigureArguments.point(p, 3, "goal");
        assertArrayEquals(p, copy);
        assertNotSame(p, copy);
        assertArrayEquals(new double[] {4, 5}, FigureArguments.point(new double[] {4, 5}, 2, "goal"));
    }

    @Test
    void point_wrongLengthOrNotFinite_messageNamesTheFormAndTheValue() {
        assertEquals("goal must be {x, y} with finite numbers, got [1.0, 2.0, 3.0]", assertThrows(
                IllegalArgumentException.class, () -> FigureArguments.point(new double[] {1, 2, 3}, 2, "goal"))
                .getMessage());
        assertEquals("joint 1 must be {x, y, z} with finite numbers, got [1.0, NaN, 3.0]", assertThrows(
                IllegalArgumentException.class,
                () -> FigureArguments.point(new double[] {1, Double.NaN, 3}, 3, "joint 1")).getMessage());
        assertEquals("goal", assertThrows(NullPointerException.class, () -> FigureArguments.point(null, 2, "goal"))
                .getMessage());
    }

    @Test
    void addPoints_addsCopiesInOrder_orNothingWhenAPointIsBad() {
        List<double[]> into = new ArrayList<>();
        List<double[]> points = List.of(new double[] {1, 2}, new double[] {3, 4}, new double[] {5});
        assertEquals("end point 2 must be {x, y} with finite numbers, got [5.0]", assertThrows(
                IllegalArgumentException.class, () -> FigureArguments.addPoints(points, 2, "end point", into))
                .getMessage());
        assertEquals(List.of(), into);
        FigureArguments.addPoints(points.subList(0, 2), 2, "end point", into);
        assertEquals(List.of("[1.0, 2.0]", "[3.0, 4.0]"), into.stream().map(Arrays::toString).toList());
        assertNotSame(points.get(0), into.get(0));
        assertEquals("points", assertThrows(NullPointerException.class,
                () -> FigureArguments.addPoints(null, 2, "end point", into)).getMessage());
    }
}
