package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.tasks.arm.GoalSampling;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;

class EpisodeRowTest {

    @Test
    void header_isTheSharedSchema() {
        assertEquals("joints,arm_length,precision,neighborhood,error_margin,endogenous_weight,train,exploit,goals,"
                + "episode,seed,mean_error,median_error,std_error,contexts,endogenous_kept,endogenous_proposed,"
                + "mean_neighborhood,created,destroyed,extensions,good,bad,failed_fits,learning_s,exploitation_s",
                EpisodeRow.HEADER);
    }

    @Test
    void toCsvLine_writesJavaNumberSpellings() {
        EpisodeRow row = Rows.row(3, 0.0213);
        assertEquals("2,50.0,0.03,0.0,1.0,0.1,50,20,area,3,1003,0.0213,0.01065,0.005,13,5,9,1.5,12,2,3,40,6,0,"
                + "0.25,0.01", row.toCsvLine());
    }

    @Property
    void parse_roundTripsEveryValue(@ForAll @IntRange(min = 2, max = 40) int joints, @ForAll double meanError,
            @ForAll double medianError, @ForAll long seed, @ForAll long kept, @ForAll int contexts,
            @ForAll double neighborhoodSize, @ForAll double seconds, @ForAll boolean radius) {
        GridCell cell = new GridCell(joints, 50, 0.01, 4, 1, 0.1, 1000, 200,
                radius ? GoalSampling.RADIUS : GoalSampling.AREA);
        EpisodeRow row = new EpisodeRow(cell, 7, seed, meanError, medianError, 0.5, contexts, kept, kept, neighborhoodSize,
                1, 2, 3, 4, 5, 6, seconds, seconds);
        assertEquals(row, EpisodeRow.parse(row.toCsvLine()));
    }

    @Test
    void parse_wrongFieldCount_throws() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> EpisodeRow.parse("1,2,3"));
        assertEquals("expected 26 fields, got 3", e.getMessage());
    }

    @Test
    void parse_badNumber_namesTheColumn() {
        String line = Rows.row(0, 0.02).toCsvLine().replace(",0.02,", ",0.02x,");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> EpisodeRow.parse(line));
        assertEquals("mean_error must be a number, got '0.02x'", e.getMessage());
    }

    @Test
    void parse_badGoals_throws() {
        String line = Rows.row(0, 0.02).toCsvLine().replace(",area,", ",disk,");
        assertThrows(IllegalArgumentException.class, () -> EpisodeRow.parse(line));
    }

    @Test
    void sameOutcome_ignoresOnlyTheTimeColumns() {
        EpisodeRow a = Rows.row(0, 0.02);
        EpisodeRow slower = new EpisodeRow(a.cell(), 0, a.seed(), a.meanError(), a.medianError(), a.stdError(),
                a.contexts(), a.endogenousKept(), a.endogenousProposed(), a.meanNeighborhood(), a.created(),
                a.destroyed(), a.extensions(), a.good(), a.bad(), a.failedFits(), 9.0, 9.0);
        assertTrue(a.sameOutcome(slower));
        assertFalse(a.sameOutcome(Rows.row(0, 0.03)));
    }
}
