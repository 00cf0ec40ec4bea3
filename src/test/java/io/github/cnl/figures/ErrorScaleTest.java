package io.github.cnl.figures;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.jfree.data.xy.YIntervalSeries;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The log or linear error axis, its round ticks, and what the subtitles say of the protocol. */
class ErrorScaleTest {

    @TempDir
    Path dir;

    @Test
    void logOnlyWhenTheMeansSpanADecadeAndArePositive() {
        assertTrue(ErrorScale.fit(List.of(1.6, 0.001)).log());
        assertTrue(ErrorScale.fit(List.of(1.0, 0.1)).log());
        assertFalse(ErrorScale.fit(List.of(1.0, 0.11)).log());
        assertFalse(ErrorScale.fit(List.of(1.6, 0.0)).log(), "a zero cannot be drawn on a log axis");
    }

    @Test
    void logPoints_atLog10_withTheLowerBarCutAtATenthOfTheMean() {
        YIntervalSeries s = new YIntervalSeries("s");
        ErrorScale log = ErrorScale.fit(List.of(10.0, 0.1));
        log.add(s, 1, new Spread(0.1, 0.05, 3));
        log.add(s, 2, new Spread(1, 2, 3));
        assertEquals(-1, s.getYValue(0), 1e-12);
        assertEquals(Math.log10(0.05), s.getYLowValue(0), 1e-12);
        assertEquals(Math.log10(0.15), s.getYHighValue(0), 1e-12);
        assertEquals(-1, s.getYLowValue(1), 1e-12, "1 - 2 < 0: cut at 1 / 10");
        YIntervalSeries linear = new YIntervalSeries("l");
        ErrorScale.fit(List.of(1.0, 0.5)).add(linear, 1, new Spread(1, 2, 3));
        assertEquals(-1, linear.getYLowValue(0), 1e-12);
    }

    @Test
    void aMeanBelowTheFloor_isDrawnAtTheFloor_marked_withoutStretchingTheAxis() {
        YIntervalSeries s = new YIntervalSeries("s", false, true);
        ErrorScale log = ErrorScale.fit(List.of(1.5, 5e-9));
        assertTrue(log.log());
        log.add(s, 0, new Spread(1.5, 0.1, 3));
        log.add(s, 1, new Spread(5e-9, 1e-9, 3));
        log.add(s, 2, new Spread(2e-5, 5e-5, 3));
        double floor = Math.log10(ErrorScale.FLOOR_PERCENT);
        assertEquals(floor, s.getYValue(1), 1e-12);
        assertEquals(floor, s.getYLowValue(1), 1e-12);
        assertEquals(floor, s.getYLowValue(2), 1e-12, "a bar reaching below the floor is cut at it");
        for (int i = 0; i < s.getItemCount(); i++) {
            assertTrue(s.getYLowValue(i) >= floor, "nothing below the floor: " + s.getYLowValue(i));
        }
        assertFalse(log.atFloor(s, 0));
        assertTrue(log.atFloor(s, 1));
        assertFalse(log.atFloor(s, 2));
        assertTrue(log.anyAtFloor());
        assertTrue(ErrorScale.floorLegend().getLabel().contains("below 0.00001 %"),
                ErrorScale.floorLegend().getLabel());
    }

    @Test
    void meansBelowTheFloor_countAtTheFloorForTheChoiceOfScale() {
        assertFalse(ErrorScale.fit(List.of(ErrorScale.FLOOR_PERCENT * 5, 1e-12)).log(),
                "within a decade of the floor: nothing to show on a log axis");
    }

    @Test
    void tickLabels_allInPlainDecimals() {
        assertEquals("0.0000001", LogScaleAxis.label(1e-7));
        assertEquals("0.00001", LogScaleAxis.label(1e-5));
        assertEquals("0.2", LogScaleAxis.label(0.2));
        assertEquals("1", LogScaleAxis.label(1));
        assertEquals("1000", LogScaleAxis.label(1000));
    }

    @Test
    void roundTicks_oneTwoThreeFive_oneTwoFive_orPowersOfTenOverMoreThanThreeDecades() {
        assertEquals(List.of(0.1, 0.2, 0.5, 1.0, 2.0), LogScaleAxis.roundValues(-1.05, 0.6));
        assertEquals(List.of(0.2, 0.3, 0.5, 1.0, 2.0, 3.0), LogScaleAxis.roundValues(-0.8, 0.55));
        assertEquals(List.of(1.0E-4, 0.001, 0.01, 0.1, 1.0), LogScaleAxis.roundValues(-4.2, 0.3));
    }

    @Test
    void protocol_readFromThePlanBesideTheRows() throws IOException {
        Path csv = dir.resolve("compare.csv");
        assertEquals("", ComparisonProtocol.beside(csv).describe(0), "no plan, nothing said");
        assertEquals("1000 learning situations", ComparisonProtocol.beside(csv).describe(1000), "the rows' count");
        Files.writeString(dir.resolve("plan.txt"), "# comment=x\nstudy=compare\ntask=planar\ntrain=250,1000\n"
                + "exploit=200\ngoals=radius\n");
        ComparisonProtocol p = ComparisonProtocol.beside(csv);
        assertEquals("planar arm, 1000 learning situations, 200 goals uniform in radius", p.describe(1000));
        assertEquals("planar arm, 200 goals uniform in radius", p.describe(0));
    }
}
