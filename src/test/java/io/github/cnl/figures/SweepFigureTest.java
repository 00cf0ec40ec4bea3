package io.github.cnl.figures;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.experiment.CsvTable;
import io.github.cnl.experiment.PngAssert;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import org.jfree.chart.JFreeChart;
import org.jfree.data.xy.YIntervalSeriesCollection;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SweepFigureTest {

    @TempDir
    Path dir;

    private static final String HEADER = "joints,precision,neighborhood,goals,episode,mean_error,mean_neighborhood\n";

    private CsvTable table(String rows) throws IOException {
        Path file = dir.resolve("episodes.csv");
        Files.writeString(file, HEADER + rows);
        return CsvTable.read(file);
    }

    private static YIntervalSeriesCollection data(Optional<JFreeChart> chart) {
        return (YIntervalSeriesCollection) chart.orElseThrow().getXYPlot().getDataset();
    }

    @Test
    void chart_meanAndSampleStdPerCell_inPercent() throws IOException {
        CsvTable t = table("2,0.01,0,area,0,0.02,0\n2,0.01,0,area,1,0.04,0\n3,0.01,0,area,0,0.05,0\n"
                + "2,0.03,0,area,0,0.06,0\n");
        YIntervalSeriesCollection d = data(SweepFigure.builder("joints", "precision").build().chart(t));

        assertEquals(2, d.getSeriesCount());
        assertEquals("\u03c1 = 1 %", d.getSeriesKey(0));
        assertEquals("\u03c1 = 3 %", d.getSeriesKey(1));
        assertEquals(2, d.getItemCount(0));
        assertEquals(2.0, d.getXValue(0, 0));
        assertEquals(3.0, d.getYValue(0, 0), 1e-12, "mean of 2 % and 4 %");
        // sample std of 2 and 4 is sqrt(2)
        assertEquals(3.0 + Math.sqrt(2), d.getEndYValue(0, 0), 1e-12);
        assertEquals(3.0 - Math.sqrt(2), d.getStartYValue(0, 0), 1e-12);
        assertEquals(5.0, d.getYValue(0, 1), 1e-12);
        assertEquals(5.0, d.getEndYValue(0, 1), 1e-12, "one episode: no spread");
    }

    @Test
    void chart_outcomeOnX_pointsAtCellMeans_joinedInOrderOfKn() throws IOException {
        // mean_neighborhood decreases with k_N here, so ordering by x would reverse the points
        CsvTable t = table("2,0.03,0,area,0,0.05,9\n2,0.03,0,area,1,0.05,11\n2,0.03,4,area,0,0.04,5\n"
                + "2,0.03,8,area,0,0.03,1\n");
        YIntervalSeriesCollection d = data(SweepFigure.builder("mean_neighborhood", "joints")
                .orderBy("neighborhood").build().chart(t));

        assertEquals(1, d.getSeriesCount());
        assertEquals("2 joints", d.getSeriesKey(0));
        assertEquals(List.of(10.0, 5.0, 1.0), List.of(d.getXValue(0, 0), d.getXValue(0, 1), d.getXValue(0, 2)));
    }

    @Test
    void chart_whereFilters_keepOnlyMatchingCells() throws IOException {
        CsvTable t = table("2,0.01,0,area,0,0.02,0\n2,0.03,0,area,0,0.06,0\n2,0.03,4,area,0,0.01,3\n");
        YIntervalSeriesCollection d = data(SweepFigure.builder("joints", "precision").where("neighborhood", 0)
                .where("precision", 0.03).build().chart(t));
        assertEquals(1, d.getSeriesCount());
        assertEquals(1, d.getItemCount(0));
        assertEquals(6.0, d.getYValue(0, 0), 1e-12);
    }

    @Test
    void chart_anotherParameterVaries_seriesAreSplitByIt() throws IOException {
        CsvTable t = table("2,0.03,0,area,0,0.02,0\n2,0.03,0,radius,0,0.03,0\n");
        YIntervalSeriesCollection d = data(SweepFigure.builder("joints", "precision").build().chart(t));
        assertEquals(2, d.getSeriesCount());
        assertEquals("\u03c1 = 3 %, goals: area", d.getSeriesKey(0));
        assertEquals("\u03c1 = 3 %, goals: radius", d.getSeriesKey(1));
    }

    @Test
    void chart_dodge_shiftsSeriesSymmetrically() throws IOException {
        CsvTable t = table("2,0.01,0,area,0,0.02,0\n2,0.03,0,area,0,0.06,0\n");
        YIntervalSeriesCollection d = data(SweepFigure.builder("joints", "precision").dodge(0.4).build().chart(t));
        assertEquals(1.8, d.getXValue(0, 0), 1e-12);
        assertEquals(2.2, d.getXValue(1, 0), 1e-12);
    }

    @Test
    void write_noMatchingCell_writesNothing() throws IOException {
        Files.writeString(dir.resolve("episodes.csv"), HEADER + "2,0.01,0,area,0,0.02,0\n");
        Path png = dir.resolve("out.png");
        Optional<Path> written = SweepFigure.builder("joints", "precision").where("precision", 0.03).build()
                .write(dir.resolve("episodes.csv"), png);
        assertTrue(written.isEmpty());
        assertFalse(Files.exists(png));
    }

    @Test
    void write_userSweep_pngOfTheRequestedSize() throws IOException {
        Files.writeString(dir.resolve("episodes.csv"), HEADER
                + "2,0.03,0,area,0,0.05,9\n2,0.03,4,area,0,0.04,5\n3,0.03,0,area,0,0.06,9\n3,0.03,4,area,1,0.05,5\n");
        Path png = dir.resolve("sub/error-vs-kN.png");
        Optional<Path> written = SweepFigure.builder("neighborhood", "joints").size(640, 480).build()
                .write(dir.resolve("episodes.csv"), png);
        assertEquals(Optional.of(png), written);
        PngAssert.assertPicture(png, 640, 480, 10);
    }

    @Test
    void chart_defaultTitle_namesBothAxesInWords() throws IOException {
        CsvTable t = table("2,0.03,0,area,0,0.05,9\n");
        JFreeChart chart = SweepFigure.builder("neighborhood", "joints").build().chart(t).orElseThrow();
        assertEquals("Mean goal error against neighbourhood multiplier k_N", chart.getTitle().getText());
        assertEquals("mean goal error (% of the reach diameter 2L)", chart.getXYPlot().getRangeAxis().getLabel());
    }

    @Test
    void chart_logX_drawsLog10OfOnePlusX_andTicksAtRoundValuesOfX() throws IOException {
        CsvTable t = table("2,0.03,0,area,0,0.05,0\n2,0.03,4,area,0,0.04,9\n2,0.03,8,area,0,0.03,99\n");
        JFreeChart chart = SweepFigure.builder("mean_neighborhood", "joints").orderBy("neighborhood").logX().build()
                .chart(t).orElseThrow();
        YIntervalSeriesCollection d = (YIntervalSeriesCollection) chart.getXYPlot().getDataset();
        assertEquals(List.of(0.0, 1.0, 2.0), List.of(d.getXValue(0, 0), d.getXValue(0, 1), d.getXValue(0, 2)));
        assertTrue(chart.getXYPlot().getDomainAxis() instanceof LogOnePlusAxis);
        assertTrue(chart.getXYPlot().getDomainAxis().getLabel().endsWith(", logarithmic axis"));
        assertEquals(List.of(0.0, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0), LogOnePlusAxis.tickValues(0, 2), "up to 99");
        assertEquals(100.0, LogOnePlusAxis.tickValues(0, Math.log10(101)).get(7));
        assertEquals(List.of(0.0, 1.0, 10.0, 100.0, 1000.0, 10_000.0, 100_000.0), LogOnePlusAxis.tickValues(-0.1, 5.3),
                "over more than three decades only the powers of ten");
    }

    @Test
    void chart_logX_negativeX_isRefusedNamingTheColumn() throws IOException {
        CsvTable t = table("2,0.03,0,area,0,0.05,-1\n");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> SweepFigure.builder("mean_neighborhood", "joints").logX().build().chart(t));
        assertTrue(e.getMessage().contains("mean_neighborhood") && e.getMessage().contains(">= 0"), e.getMessage());
    }

    @Test
    void chart_titlePlaceholder_namesTheSeriesDrawn() throws IOException {
        CsvTable three = table("3,0.03,0,area,0,0.05,0\n3,0.03,8,area,0,0.04,50\n");
        SweepFigure figure = SweepFigure.builder("mean_neighborhood", "joints").where("joints", 2, 3, 6)
                .title("Error, " + SweepFigure.SERIES_PLACEHOLDER).build();
        assertEquals("Error, 3 joints", figure.chart(three).orElseThrow().getTitle().getText());
        CsvTable several = table("2,0.03,0,area,0,0.05,0\n3,0.03,0,area,0,0.05,0\n6,0.03,0,area,0,0.05,0\n");
        assertEquals("Error, 2, 3 and 6 joints", figure.chart(several).orElseThrow().getTitle().getText());
    }

    @Test
    void chart_fewerDistinctXThanRequired_drawsNothing() throws IOException {
        CsvTable one = table("3,0.01,0,area,0,0.05,0\n3,0.03,0,area,0,0.05,0\n");
        SweepFigure figure = SweepFigure.builder("joints", "precision").minimumXValues(2).build();
        assertTrue(figure.chart(one).isEmpty(), "one arm size: a point per series is no curve");
        CsvTable two = table("3,0.03,0,area,0,0.05,0\n6,0.03,0,area,0,0.05,0\n");
        assertTrue(figure.chart(two).isPresent());
        assertThrows(IllegalArgumentException.class, () -> SweepFigure.builder("joints", "precision").minimumXValues(0));
    }

    @Test
    void chart_axesLeaveRoomAroundTheData_soMarkersAtZeroAreWhole() throws IOException {
        CsvTable t = table("2,0.03,0,area,0,0.05,0\n2,0.03,4,area,0,0.04,20\n");
        JFreeChart chart = SweepFigure.builder("mean_neighborhood", "joints").build().chart(t).orElseThrow();
        assertTrue(chart.getXYPlot().getDomainAxis().getLowerBound() < 0, "room left of x = 0");
        assertTrue(chart.getXYPlot().getDomainAxis().getUpperBound() > 20, "room right of the last point");
    }

    @Test
    void chart_missingColumn_namesIt() throws IOException {
        CsvTable t = table("2,0.03,0,area,0,0.05,9\n");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> SweepFigure.builder("endogenous_kept", "joints").build().chart(t));
        assertTrue(e.getMessage().contains("lacks column(s) [endogenous_kept]"), e.getMessage());
    }

    @Test
    void builder_badArguments_areRejectedWithTheirRange() {
        assertThrows(IllegalArgumentException.class, () -> SweepFigure.builder("joints", "mean_error"));
        assertThrows(IllegalArgumentException.class, () -> SweepFigure.builder(" ", "joints"));
        SweepFigure.Builder b = SweepFigure.builder("joints", "precision");
        assertThrows(IllegalArgumentException.class, () -> b.where("neighborhood"));
        assertThrows(IllegalArgumentException.class, () -> b.where("neighborhood", Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> b.yScale(0));
        assertThrows(IllegalArgumentException.class, () -> b.dodge(-1));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> b.size(50, 400));
        assertEquals("width must be in [100, 10000] pixels, got 50", e.getMessage());
    }
}
