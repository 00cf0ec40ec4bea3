package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class ColumnsTest {

    @Test
    void number_dropsRoundOffAndTrailingZeros() {
        assertEquals("3", Columns.number(0.03 * 100));
        assertEquals("0.1", Columns.number(0.1));
        assertEquals("16", Columns.number(16.0));
        assertEquals("2.5", Columns.number(2.5));
    }

    @Test
    void describe_paperParameters_inTheirOwnWords() {
        assertEquals("\u03c1 = 1 %", Columns.describe("precision", 0.01));
        assertEquals("6 joints", Columns.describe("joints", 6.0));
        assertEquals("k_N = 8", Columns.describe("neighborhood", 8.0));
        assertEquals("goals: radius", Columns.describe("goals", "radius"));
        assertEquals("custom = 0.5", Columns.describe("custom", 0.5));
    }

    @Test
    void scale_errorsInPercent_othersAsTheyAre() {
        assertEquals(100, Columns.scale("mean_error"));
        assertEquals(1, Columns.scale("mean_neighborhood"));
    }
}
