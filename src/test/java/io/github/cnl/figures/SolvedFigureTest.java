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
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.LegendItemCollection;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.chart.title.TextTitle;
import org.jfree.data.xy.XYDataset;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SolvedFigureTest {

    static final String HEADER = "method,joints,attempts,train,episode,seed,mean_error,solved_1mm\n";

    private static final ComparisonProtocol PANDA = new ComparisonProtocol(Map.of("task", "urdf", "urdf", "panda",
            "exploit", "40", "goals", "area"));

    @TempDir
    Path dir;

    /**
     * A robot's rows: every method at every train and (for the closed loop) attempt count, two
     * episodes each; the closed loop solves more with more attempts and more situations, damped
     * least squares nearly everything, the others nothing.
     */
    static String robotRows(List<String> methods, List<Integer> trains, List<Integer> attempts) {
        StringBuilder s = new StringBuilder();
        for (String m : methods) {
            boolean executes = m.equals("closed-loop");
            for (int t : trains) {
                for (int k : executes ? attempts : List.of(0)) {
                    for (int e = 0; e < 2; e++) {
                        double solved = executes ? Math.min(1, k * t / 10000.0 + 0.1 * e)
                                : m.equals("damped-least-squares") ? 1 - 0.025 * e : 0;
                        s.append(m).append(",7,").append(k).append(',').append(t).append(',').append(e)
                                .append(",7,0.01,").append(solved).append('\n');
                    }
                }
            }
        }
        return s.toString();
    }

    private List<ComparisonRow> rows(String header, String rows) throws IOException {
        return ComparisonRow.read(CsvTable.read(Files.writeString(dir.resolve("compare.csv"), header + rows)));
    }

    @Test
    void applies_onlyToRowsWithMeasuredSolveRates() throws IOException {
        assertFalse(SolvedFigure.applies(rows("method,joints,attempts,train,episode,seed,mean_error\n",
                "closed-loop,2,1,1000,0,7,0.01\nclosed-loop,2,3,1000,0,7,0.005\n")), "no solved_1mm column");
        assertFalse(SolvedFigure.applies(rows(HEADER, "closed-loop,2,1,1000,0,7,0.01,\nnearest-neighbour,2,0,1000,0,7,"
                + "0.02,\n")), "an arm in length units: empty fields");
        assertTrue(SolvedFigure.applies(rows(HEADER, "nearest-neighbour,7,0,1000,0,7,0.02,0\n")),
                "one measured row is enough, even a share of 0");
        assertFalse(SolvedFigure.applies(rows(HEADER, "jacobian,6,0,1000,0,7,0.02,0.5\njacobian,7,0,1000,0,7,0.02,0.5\n")),
                "two chains of different joint counts");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> SolvedFigure.chart(rows(HEADER, "closed-loop,2,1,1000,0,7,0.01,\n"), PANDA));
        assertTrue(e.getMessage().contains("solved_1mm"), e.getMessage());
    }

    @Test
    void closedLoopLinesPerTrainCount_atTheirAttempts_openLoopMarkersAtZero_eachInItsOwnPlace() throws IOException {
        List<String> methods = List.of("nearest-neighbour", "jacobian", "damped-least-squares", "closed-loop");
        List<SolvedFigure.Series> series = SolvedFigure.series(rows(HEADER,
                robotRows(methods, List.of(1000, 3000, 10000), List.of(1, 2, 5))));
        assertEquals(4 * 3, series.size(), "one series per method and learning-situation count");
        List<SolvedFigure.Series> lines = series.stream().filter(SolvedFigure.Series::line).toList();
        assertEquals(List.of("closed-loop", "closed-loop", "closed-loop"), lines.stream()
                .map(SolvedFigure.Series::method).toList());
        assertEquals(List.of(1000.0, 3000.0, 10000.0), lines.stream().map(SolvedFigure.Series::train).toList());
        for (SolvedFigure.Series line : lines) {
            assertEquals(List.of(1, 2, 5), line.points().stream().map(SolvedFigure.Point::attempts).toList());
            for (SolvedFigure.Point p : line.points()) {
                assertEquals(p.attempts(), p.x(), 0.26, "a closed-loop point near its k");
            }
        }
        assertTrue(lines.get(0).points().get(0).x() < lines.get(1).points().get(0).x()
                && lines.get(1).points().get(0).x() < lines.get(2).points().get(0).x(),
                "the train counts are shifted apart at one k, in order");
        SolvedFigure.Point k2At3000 = lines.get(1).points().get(1);
        assertEquals(100 * (0.6 + 0.7) / 2, k2At3000.percent().mean(), 1e-9, "the mean over the episodes, in %");
        assertEquals(100 * Math.sqrt(0.005), k2At3000.percent().std(), 1e-9, "their sample standard deviation");
        assertEquals(2, k2At3000.percent().count());
        Set<Double> atZero = new HashSet<>();
        int markers = 0;
        for (SolvedFigure.Series s : series) {
            for (SolvedFigure.Point p : s.points()) {
                if (p.attempts() == 0) {
                    assertTrue(p.x() > -0.9 && p.x() < 0.7, "a marker near 0, clear of k = 1: " + p.x());
                    atZero.add(p.x());
                    markers++;
                }
            }
        }
        assertEquals(3 * 3, markers, "three methods that do not execute, three train counts");
        assertEquals(markers, atZero.size(), "each marker at 0 has its own place");
    }

    @Test
    void chart_aLinearAxisFrom0To100_coloursByTrain_shapesByMethod_theRobotInTheSubtitle() throws IOException {
        List<String> methods = List.of("nearest-neighbour", "damped-least-squares", "closed-loop");
        JFreeChart chart = SolvedFigure.chart(rows(HEADER, robotRows(methods, List.of(1000, 3000), List.of(1, 5))),
                PANDA);
        ValueAxis y = chart.getXYPlot().getRangeAxis();
        assertFalse(y instanceof LogScaleAxis);
        assertTrue(y.getLowerBound() <= 0 && y.getLowerBound() > -5 && y.getUpperBound() >= 100
                && y.getUpperBound() < 105, "0 to 100 %, with room for a marker: " + y.getRange());
        assertTrue(y.getLabel().contains("1 mm (%)"), y.getLabel());
        XYDataset data = chart.getXYPlot().getDataset();
        for (int s = 0; s < data.getSeriesCount(); s++) {
            for (int i = 0; i < data.getItemCount(s); i++) {
                double high = ((org.jfree.data.xy.IntervalXYDataset) data).getEndYValue(s, i);
                assertTrue(high <= 100, "an error bar stops at 100 %: " + high);
            }
        }
        assertEquals(ChartStyle.color(1), chart.getXYPlot().getRenderer().getSeriesPaint(1),
                "nearest neighbour at 3000 situations in the second colour");
        assertEquals(ChartStyle.color(1), chart.getXYPlot().getRenderer().getSeriesPaint(3),
                "the closed loop at 3000 situations in the same colour");
        LegendItemCollection legend = chart.getXYPlot().getLegendItems();
        List<String> labels = new ArrayList<>();
        for (int i = 0; i < legend.getItemCount(); i++) {
            labels.add(legend.get(i).getLabel());
        }
        assertEquals(List.of("1000 learning situations", "3000 learning situations",
                "nearest neighbour (the data only)", "cnl, closed loop", "damped least squares (needs the arm's model)"),
                labels);
        String subtitle = ((TextTitle) chart.getSubtitle(0)).getText();
        assertTrue(subtitle.startsWith("panda robot, 40 goals from postures uniform in the joint limits; mean \u00b1 std"
                + " over 2 episodes per point"), subtitle);
        assertTrue(subtitle.contains("markers at 0"), subtitle);
    }

    @Test
    void aRobotsComparison_getsTheSolvedFigure_writtenHeadlessAtItsSize() throws IOException {
        Path csv = Files.writeString(dir.resolve("compare.csv"), HEADER + robotRows(List.of("nearest-neighbour",
                "jacobian", "closed-loop"), List.of(1000, 3000), List.of(1, 2, 5)));
        Files.writeString(dir.resolve("plan.txt"), "# plan\nstudy=compare\ntask=urdf\nurdf=panda\ntip=\nexploit=40\n");
        assertEquals(List.of("compare.png", "attempts.png", "train.png", "solved.png"), ComparisonFigures.fileNames(csv));
        List<Path> written = ComparisonFigures.writeAll(csv, dir.resolve("figs"));
        assertEquals(dir.resolve("figs").resolve(ComparisonFigures.SOLVED_FILE), written.get(3));
        assertEquals("true", System.getProperty("java.awt.headless"));
        PngAssert.assertPicture(written.get(3), SolvedFigure.WIDTH, SolvedFigure.HEIGHT, 10);
    }

    @Test
    void aSolveRateThatIsNotAShare_isRefusedNamingTheColumnAndTheLine() throws IOException {
        for (String bad : List.of("1.5", "-0.1", "many", "NaN")) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> rows(HEADER,
                    "nearest-neighbour,7,0,1000,0,7,0.02,0.5\nnearest-neighbour,7,0,1000,1,7,0.02," + bad + "\n"));
            assertTrue(e.getMessage().contains("line 3") && e.getMessage().contains("solved_1mm")
                    && e.getMessage().contains(bad), e.getMessage());
        }
        Path csv = Files.writeString(dir.resolve("compare.csv"), HEADER + "jacobian,7,0,1000,0,7,0.02,2\n");
        assertThrows(IllegalArgumentException.class, () -> ComparisonFigures.writeAll(csv, dir.resolve("out")));
        assertFalse(Files.exists(dir.resolve("out")), "nothing written");
    }
}
