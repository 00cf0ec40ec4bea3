package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.studies.AnswerMethods;
import io.github.cnl.studies.ArmAxes;
import io.github.cnl.studies.ArmStudies;
import io.github.cnl.tasks.arm.GoalSampling;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;

class SeedPlanTest {

    private static final Grid PAPER = ArmStudies.paperGrid();

    @Test
    void seedsUnchangedWhenAnAxisIsAdded() {
        Axis<Integer> extraSeeded = Axis.ints("gravity", 0, true, v -> v >= 0, ">= 0");
        Axis<Double> extraPlain = Axis.doubles("noise", 0.5, false, v -> v >= 0, ">= 0");
        Schema sweep = ArmStudies.sweepSchema();
        List<Axis<?>> columns = new ArrayList<>(sweep.columns());
        columns.add(3, extraSeeded);
        columns.add(extraPlain);
        Schema extended = new Schema(sweep.name(), sweep.rowsFile(), columns, List.of(), sweep.metrics());
        SeedPlan plan = new SeedPlan(0, 15);
        Grid.Builder grid = Grid.builder(extended);
        for (Axis<?> axis : sweep.columns()) {
            copy(grid, axis, PAPER);
        }
        List<PlannedEpisode> before = plan.episodes(PAPER.cells());
        List<PlannedEpisode> after = plan.episodes(grid.build().cells());
        assertEquals(1620, after.size());
        for (int i = 0; i < before.size(); i++) {
            assertEquals(before.get(i).episode(), after.get(i).episode());
            assertEquals(before.get(i).cell().csvFields(), strip(after.get(i).cell()), "cell " + i);
            assertEquals(before.get(i).seed(), after.get(i).seed(), "seed of episode " + i);
        }
        Cell moved = Grid.builder(extended).value(extraSeeded, 1).build().cells().get(0);
        assertNotEquals(plan.seed(moved, 0), plan.seed(Grid.builder(extended).build().cells().get(0), 0),
                "a seed axis away from its default changes the seed");
    }

    private static <T> void copy(Grid.Builder grid, Axis<T> axis, Grid from) {
        List<T> values = new ArrayList<>();
        from.values(axis).forEach(v -> values.add(axis.type().cast(v)));
        grid.values(axis, values);
    }

    private static List<String> strip(Cell extended) {
        List<String> f = new ArrayList<>(extended.csvFields());
        f.remove(f.size() - 1);
        f.remove(3);
        return f;
    }

    @Test
    void seed_isDeriveOfTheBaseTheHashOfTheSeedTextAndTheEpisode() {
        Cell three = ArmStudies.sweepGrid().value(ArmAxes.NEIGHBORHOOD, 8.0).build().cells().get(0);
        Cell two = ArmStudies.sweepGrid().value(ArmAxes.JOINTS, 2).value(ArmAxes.ARM_LENGTH, 60.0).build().cells()
                .get(0);
        assertEquals("", three.seedText());
        assertEquals("arm_length=60.0\njoints=2\n", two.seedText());
        assertEquals(SeededRandom.derive(7, three.seedHash(), 4), new SeedPlan(7, 15).seed(three, 4));
        assertEquals(0xE3B0C44298FC1C14L, three.seedHash(), "the first bytes of SHA-256 of the empty text");
    }

    @Test
    void cellsDifferingOnlyInAxesOutsideTheSeed_shareTheirSeeds() {
        SeedPlan plan = new SeedPlan(7, 3);
        Grid grid = ArmStudies.sweepGrid().parse(ArmAxes.NEIGHBORHOOD, "0,8").parse(ArmAxes.PRECISION, "0.01,0.03")
                .parse(ArmAxes.TRAIN, "500,1000").parse(ArmAxes.GOALS, "area,radius").build();
        Set<Long> seeds = new HashSet<>();
        for (PlannedEpisode p : plan.episodes(grid.cells())) {
            seeds.add(p.seed());
        }
        assertEquals(3, seeds.size(), "one seed per episode: the same postures and goals in every cell");
    }

    @Test
    void seed_differsWithEpisodeSeedAxesAndBase() {
        SeedPlan plan = new SeedPlan(7, 15);
        Cell three = ArmStudies.sweepGrid().build().cells().get(0);
        Cell six = ArmStudies.sweepGrid().value(ArmAxes.JOINTS, 6).build().cells().get(0);
        Cell longer = ArmStudies.sweepGrid().value(ArmAxes.ARM_LENGTH, 60.0).build().cells().get(0);
        Set<Long> seeds = new HashSet<>(List.of(plan.seed(three, 0), plan.seed(three, 1), plan.seed(six, 0),
                plan.seed(longer, 0), new SeedPlan(8, 15).seed(three, 0)));
        assertEquals(5, seeds.size());
    }

    @Test
    void comparisonAndSweep_giveTheSameJointsTheSameSeeds() {
        SeedPlan plan = new SeedPlan(0, 2);
        Cell sweep = ArmStudies.sweepGrid().value(ArmAxes.JOINTS, 6).value(ArmAxes.GOALS, GoalSampling.RADIUS).build()
                .cells().get(0);
        Cell compare = ArmStudies.comparisonGrid().value(ArmAxes.JOINTS, 6)
                .value(ArmAxes.METHOD, AnswerMethods.NEAREST_NEIGHBOUR).build().cells().get(0);
        assertEquals(plan.seed(sweep, 1), plan.seed(compare, 1));
    }

    @Test
    void episodes_independentOfListOrderAndOfTheOtherCells() {
        SeedPlan plan = new SeedPlan(1, 2);
        List<Cell> a = TinySweeps.grid(List.of(2, 3), List.of(0.0, 4.0)).cells();
        List<Cell> b = TinySweeps.grid(List.of(3, 2), List.of(4.0, 0.0)).cells();
        assertEquals(plan.episodes(a), plan.episodes(b));
        assertEquals(8, plan.episodes(a).size());
        assertEquals(plan.episodes(List.of(a.get(1))), plan.episodes(a).subList(2, 4));
    }

    @Test
    void episodesBelowOne_throws() {
        assertEquals("episodes must be >= 1, got 0",
                assertThrows(IllegalArgumentException.class, () -> new SeedPlan(0, 0)).getMessage());
    }
}
