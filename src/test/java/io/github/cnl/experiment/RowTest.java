package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.studies.ArmStudies;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class RowTest {

    private static final Plan PLAN = TinySweeps.plan(TinySweeps.grid(), 2, ShardSpec.WHOLE);
    private static final Cell CELL = PLAN.grid().cells().get(0);

    @Test
    void csvLine_readsBackExactly() {
        Row row = TinySweeps.row(CELL, 1, -7361010890332911541L, 0.08244007733484365);
        String line = row.toCsvLine();
        assertEquals("2,50.0,0.03,0.0,1.0,0.1,50,20,area,1,-7361010890332911541,0.08244007733484365,"
                + "0.04122003866742183,0.005,0.01,,,,,11,5,9,1.5,12,2,3,40,6,0,0.25,0.01,planar,paper,0,artificial,0", line);
        assertEquals(row, PLAN.parseRow(line));
        assertEquals(ArmStudies.sweepSchema().header().size(), line.split(",").length);
    }

    @Test
    void sameOutcome_ignoresTheWallTimesOnly() {
        Row a = TinySweeps.row(CELL, 0, 5, 0.1);
        List<Double> v = new ArrayList<>(a.values());
        v.set(v.size() - 1, 99.0);
        v.set(v.size() - 2, 98.0);
        Row slower = new Row(CELL, 0, 5, v);
        assertTrue(a.sameOutcome(slower));
        v.set(0, 0.2);
        Row other = new Row(CELL, 0, 5, v);
        assertFalse(a.sameOutcome(other));
        assertEquals("mean_error 0.1 vs 0.2", a.difference(other));
        assertFalse(a.sameOutcome(TinySweeps.row(CELL, 0, 6, 0.1)));
    }

    @Test
    void badRows_throw() {
        List<Double> v = new ArrayList<>(TinySweeps.row(CELL, 0, 5, 0.1).values());
        v.set(8, 10.5);
        assertEquals("contexts must be a whole number, got 10.5",
                assertThrows(IllegalArgumentException.class, () -> new Row(CELL, 0, 5, v)).getMessage());
        assertThrows(IllegalArgumentException.class, () -> new Row(CELL, -1, 5, TinySweeps.row(CELL, 0, 5, 0.1)
                .values()));
        assertThrows(IllegalArgumentException.class, () -> new Row(CELL, 0, 5, List.of(0.1)));
        assertThrows(IllegalArgumentException.class, () -> PLAN.parseRow("2,50.0,0.03"));
        assertThrows(IllegalArgumentException.class, () -> PLAN.parseRow(TinySweeps.row(CELL, 0, 5, 0.1).toCsvLine()
                .replace(",area,", ",disk,")));
    }

    @Test
    void checkMember_refusesCellsEpisodesAndSeedsOutsideThePlan() {
        PlannedEpisode first = PLAN.allEpisodes().get(0);
        Row good = TinySweeps.row(first.cell(), 0, first.seed(), 0.1);
        PLAN.checkMember(good);
        assertTrue(assertThrows(IllegalArgumentException.class,
                () -> PLAN.checkMember(TinySweeps.row(first.cell(), 0, first.seed() + 1, 0.1))).getMessage()
                .contains("is not the plan's"));
        assertTrue(assertThrows(IllegalArgumentException.class,
                () -> PLAN.checkMember(TinySweeps.row(first.cell(), 2, first.seed(), 0.1))).getMessage()
                .contains("beyond the plan's 2 episodes"));
        Cell outside = TinySweeps.grid(List.of(6), List.of(0.0)).cells().get(0);
        assertTrue(assertThrows(IllegalArgumentException.class,
                () -> PLAN.checkMember(TinySweeps.row(outside, 0, 1, 0.1))).getMessage().contains("not in the plan"));
    }
}
