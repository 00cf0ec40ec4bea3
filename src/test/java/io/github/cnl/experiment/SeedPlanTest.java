package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.cnl.tasks.arm.GoalSampling;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;

class SeedPlanTest {

    private static final GridCell CELL = new GridCell(3, 50, 0.03, 8, 1, 0.1, 1000, 200, GoalSampling.AREA);

    @Test
    void seed_sameCellAndEpisode_sameSeed() {
        assertEquals(new SeedPlan(7, 15).seed(CELL, 4), new SeedPlan(7, 3).seed(CELL, 4));
    }

    @Test
    void seed_differsWithEpisodeCellAndBase() {
        SeedPlan plan = new SeedPlan(7, 15);
        GridCell other = new GridCell(3, 50, 0.03, 6, 1, 0.1, 1000, 200, GoalSampling.AREA);
        GridCell radius = new GridCell(3, 50, 0.03, 8, 1, 0.1, 1000, 200, GoalSampling.RADIUS);
        Set<Long> seeds = new HashSet<>(List.of(plan.seed(CELL, 0), plan.seed(CELL, 1), plan.seed(other, 0),
                plan.seed(radius, 0), new SeedPlan(8, 15).seed(CELL, 0)));
        assertEquals(5, seeds.size());
    }

    @Test
    void experiences_independentOfListOrder() {
        SeedPlan plan = new SeedPlan(1, 2);
        List<GridCell> a = ParameterGrid.builder().joints(List.of(2, 3)).neighborhoods(List.of(0.0, 4.0)).build().cells();
        List<GridCell> b = ParameterGrid.builder().joints(List.of(3, 2)).neighborhoods(List.of(4.0, 0.0)).build().cells();
        assertEquals(plan.experiences(a), plan.experiences(b));
        assertEquals(8, plan.experiences(a).size());
    }

    @Test
    void experiences_seedOfACellIgnoresTheOtherCells() {
        SeedPlan plan = new SeedPlan(1, 3);
        List<PlannedExperience> alone = plan.experiences(List.of(CELL));
        List<GridCell> grid = ParameterGrid.builder().joints(List.of(2, 3, 6)).neighborhoods(List.of(0.0, 8.0))
                .build().cells();
        List<PlannedExperience> within = plan.experiences(grid).stream().filter(p -> p.cell().equals(CELL)).toList();
        assertEquals(alone, within);
        assertNotEquals(alone.get(0).seed(), alone.get(1).seed());
    }

    @Test
    void episodesBelowOne_throws() {
        assertEquals("episodes must be >= 1, got 0",
                assertThrows(IllegalArgumentException.class, () -> new SeedPlan(0, 0)).getMessage());
    }
}
