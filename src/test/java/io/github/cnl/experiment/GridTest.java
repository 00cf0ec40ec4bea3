package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.studies.ArmAxes;
import io.github.cnl.studies.ArmStudies;
import io.github.cnl.studies.AnswerMethods;
import java.util.List;
import java.util.stream.IntStream;
import org.junit.jupiter.api.Test;

class GridTest {

    @Test
    void defaults_oneCellOfThePapersValues() {
        List<Cell> cells = ArmStudies.sweepGrid().build().cells();
        assertEquals(1, cells.size());
        assertEquals("joints=3 arm_length=50.0 precision=0.03 neighborhood=0.0 error_margin=1.0 "
                + "endogenous_weight=0.1 train=1000 exploit=200 goals=area", cells.get(0).toString());
    }

    @Test
    void lists_sortedWithoutRepeats_soTheOrderGivenDoesNotMatter() {
        Grid a = ArmStudies.sweepGrid().parse(ArmAxes.JOINTS, "3,2,3").parse(ArmAxes.NEIGHBORHOOD, "4,0").build();
        Grid b = ArmStudies.sweepGrid().parse(ArmAxes.JOINTS, "2,3").parse(ArmAxes.NEIGHBORHOOD, "0,4").build();
        assertEquals(a, b);
        assertEquals("2,3", a.text(ArmAxes.JOINTS));
        assertEquals(4, a.cells().size());
        assertEquals(a.cells(), a.cells().stream().sorted().toList());
    }

    @Test
    void paperGrid_has108CellsSortedJointsFirst() {
        List<Cell> cells = ArmStudies.paperGrid().cells();
        assertEquals(108, cells.size());
        assertEquals(2, cells.get(0).get(ArmAxes.JOINTS));
        assertEquals(30, cells.get(107).get(ArmAxes.JOINTS));
        assertEquals(16.0, cells.get(107).get(ArmAxes.NEIGHBORHOOD));
    }

    @Test
    void settings_takeOneValue() {
        assertEquals("--exploit takes one value, got 2", assertThrows(IllegalArgumentException.class,
                () -> ArmStudies.comparisonGrid().values(ArmAxes.EXPLOIT, List.of(100, 200))).getMessage());
    }

    @Test
    void contains_onlyCellsOfItsValues() {
        Grid g = TinySweeps.grid();
        Cell inside = g.cells().get(0);
        Cell outside = TinySweeps.grid(List.of(6), List.of(0.0)).cells().get(0);
        assertTrue(g.contains(inside));
        assertFalse(g.contains(outside));
    }

    @Test
    void badValues_throwNamingTheAxis() {
        assertThrows(IllegalArgumentException.class, () -> ArmStudies.sweepGrid().values(ArmAxes.JOINTS, List.of()));
        assertEquals("joints must be in [2, 9999], got 1", assertThrows(IllegalArgumentException.class,
                () -> ArmStudies.sweepGrid().values(ArmAxes.JOINTS, List.of(1))).getMessage());
        assertThrows(IllegalArgumentException.class, () -> ArmStudies.sweepGrid().value(ArmAxes.METHOD,
                AnswerMethods.NEAREST_NEIGHBOUR));
    }

    @Test
    void tooManyCells_throws() {
        List<Integer> many = IntStream.rangeClosed(2, 1001).boxed().toList();
        List<Double> kN = IntStream.range(0, 1001).mapToObj(i -> (double) i).toList();
        assertTrue(assertThrows(IllegalArgumentException.class, () -> ArmStudies.sweepGrid()
                .values(ArmAxes.JOINTS, many).values(ArmAxes.NEIGHBORHOOD, kN).build()).getMessage()
                .startsWith("a grid may hold at most"));
    }
}
