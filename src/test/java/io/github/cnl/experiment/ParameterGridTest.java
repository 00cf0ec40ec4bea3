package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.tasks.arm.GoalSampling;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class ParameterGridTest {

    @Test
    void builder_defaults_areThePaperSingleCell() {
        List<GridCell> cells = ParameterGrid.builder().build().cells();
        assertEquals(List.of(new GridCell(3, 50, 0.03, 0, 1, 0.1, 1000, 200, GoalSampling.AREA)), cells);
    }

    @Test
    void cells_areTheProductSortedNumerically() {
        ParameterGrid grid = ParameterGrid.builder().joints(List.of(10, 2)).neighborhoods(List.of(8.0, 0.0))
                .goals(List.of(GoalSampling.RADIUS, GoalSampling.AREA)).build();
        List<GridCell> cells = grid.cells();
        assertEquals(8, cells.size());
        List<GridCell> sorted = new ArrayList<>(cells);
        sorted.sort(null);
        assertEquals(sorted, cells);
        assertEquals(2, cells.get(0).joints());
        assertEquals(0.0, cells.get(0).neighborhood());
        assertEquals(GoalSampling.AREA, cells.get(0).goals());
        assertEquals(GoalSampling.RADIUS, cells.get(1).goals());
        assertEquals(8.0, cells.get(2).neighborhood());
        assertEquals(10, cells.get(7).joints());
    }

    @Test
    void cells_sortJointsNumericallyNotAsText() {
        List<GridCell> cells = ParameterGrid.builder().joints(List.of(30, 2, 10)).build().cells();
        assertEquals(List.of(2, 10, 30), cells.stream().map(GridCell::joints).toList());
    }

    @Test
    void paper_has108Cells() {
        List<GridCell> cells = ParameterGrid.paper().cells();
        assertEquals(6 * 2 * 9, cells.size());
        assertEquals(new GridCell(2, 50, 0.01, 0, 1, 0.1, 1000, 200, GoalSampling.AREA), cells.get(0));
        assertEquals(new GridCell(30, 50, 0.03, 16, 1, 0.1, 1000, 200, GoalSampling.AREA), cells.get(107));
    }

    @Test
    void build_valueOutOfRange_throwsNamingIt() {
        assertEquals("joints must be >= 2, got 1", assertThrows(IllegalArgumentException.class,
                () -> ParameterGrid.builder().joints(List.of(3, 1)).build()).getMessage());
        assertEquals("precision must be in (0, 1], got 2.0", assertThrows(IllegalArgumentException.class,
                () -> ParameterGrid.builder().precisions(List.of(2.0)).build()).getMessage());
        assertThrows(IllegalArgumentException.class, () -> ParameterGrid.builder().neighborhoods(List.of(-1.0)).build());
        assertThrows(IllegalArgumentException.class, () -> ParameterGrid.builder().endogenousWeights(List.of(1.0)).build());
        assertThrows(IllegalArgumentException.class, () -> ParameterGrid.builder().errorMargins(List.of(0.0)).build());
        assertThrows(IllegalArgumentException.class, () -> ParameterGrid.builder().trains(List.of(0)).build());
        assertThrows(IllegalArgumentException.class, () -> ParameterGrid.builder().exploits(List.of(0)).build());
        assertThrows(IllegalArgumentException.class, () -> ParameterGrid.builder().armLengths(List.of(-5.0)).build());
    }

    @Test
    void builder_emptyList_throws() {
        assertThrows(IllegalArgumentException.class, () -> ParameterGrid.builder().joints(List.of()));
    }

    @Test
    void grid_tooLarge_throws() {
        List<Integer> many = new ArrayList<>();
        for (int i = 1; i <= 1001; i++) {
            many.add(i);
        }
        List<Double> doubles = many.stream().map(i -> (double) i).toList();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ParameterGrid.builder().joints(many).neighborhoods(doubles).build());
        assertTrue(e.getMessage().contains("at most"), e.getMessage());
    }

    @Test
    void gridCell_csvFields_roundTrip() {
        GridCell cell = new GridCell(6, 50, 0.01, 12, 1, 0.1, 1000, 200, GoalSampling.RADIUS);
        String[] fields = cell.csvFields().toArray(new String[0]);
        assertEquals(List.of("6", "50.0", "0.01", "12.0", "1.0", "0.1", "1000", "200", "radius"), cell.csvFields());
        assertEquals(cell, GridCell.fromCsv(fields, 0));
    }

    @Test
    void gridCell_key_dependsOnValuesOnly() {
        GridCell a = new GridCell(6, 50, 0.01, 12, 1, 0.1, 1000, 200, GoalSampling.AREA);
        GridCell b = ParameterGrid.builder().joints(List.of(2, 6)).precisions(List.of(0.03, 0.01))
                .neighborhoods(ListOption.doubles("k", "0:12:4")).build().cells().stream()
                .filter(a::equals).findFirst().orElseThrow();
        assertArrayEquals(a.key(), b.key());
    }
}
