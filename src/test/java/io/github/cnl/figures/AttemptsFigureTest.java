package io.github.cnl.figures;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.experiment.CsvTable;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.LegendItemCollection;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.chart.title.TextTitle;
import org.jfree.data.xy.XYDataset;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class AttemptsFigureTest {

    @TempDir
    Path dir;

    private List<ComparisonRow> rows(String rows) throws IOException {
        Path file = Files.writeString(dir.resolve("compare.csv"), "method,joints,attempts,train,episode,seed,mean_error\n"
                + rows);
        return ComparisonRow.read(CsvTable.read(file));
    }

    private static final ComparisonProtocol PLANAR = new ComparisonProtocol(Map.of("task", "planar", "exploit", "200",
            "goals", "area"));

    @Test
    void closedLoopLines_openLoopMarkersAtZero_insideTheAxis_onALogAxisOverDecades() throws IOException {
        List<ComparisonRow> rows = rows(ComparisonFiguresTest.rows(List.of("nearest-neighbour", "jacobian", "closed-loop"),
                List.of(2, 3, 6, 10, 20, 30), List.of(1000), List.of(1, 2, 3, 5)));
        JFreeChart chart = AttemptsFigure.chart(rows, PLANAR);
        XYDataset data = chart.getXYPlot().getDataset();
        assertEquals(3 * 6, data.getSeriesCount(), "one series per method and arm");
        ValueAxis x = chart.getXYPlot().getDomainAxis();
        int atZero = 0;
        for (int s = 0; s < data.getSeriesCount(); s++) {
            for (int i = 0; i < data.getItemCount(s); i++) {
                double at = data.getXValue(s, i);
                assertTrue(at > x.getLowerBound() + 0.2 && at < x.getUpperBound() - 0.2, "a marker at " + at
                        + " is well inside " + x.getRange());
                atZero += Math.abs(at) < 0.7 ? 1 : 0;
            }
        }
        assertEquals(2 * 6, atZero, "the open-loop methods at 0, one marker per arm");
        assertInstanceOf(LogScaleAxis.class, chart.getXYPlot().getRangeAxis());
        assertTrue(chart.getXYPlot().getRangeAxis().getLabel().contains("% of reach diameter"));
        LegendItemCollection legend = chart.getXYPlot().getLegendItems();
        assertEquals(6 + 3, legend.getItemCount(), "one entry per arm and per method");
        assertEquals("2 joints", legend.get(0).getLabel());
        assertEquals("cnl, closed loop", legend.get(8).getLabel());
        String subtitle = ((TextTitle) chart.getSubtitle(0)).getText();
        assertTrue(subtitle.startsWith("planar arm, 1000 learning situations, 200 goals uniform over the reachable"
                + " area; mean \u00b1 std over 2 episodes per point"), subtitle);
        assertTrue(subtitle.contains("markers at 0"), subtitle);
    }

    @Test
    void everyMethod_hasItsOwnMarker_andNoTwoMarkersAtZeroShareAPlace() throws IOException {
        List<String> methods = List.of("nearest-neighbour", "damped-least-squares", "learner-kN0", "learner-kN-best",
                "jacobian", "closed-loop");
        JFreeChart chart = AttemptsFigure.chart(rows(ComparisonFiguresTest.rows(methods, List.of(2, 3, 6),
                List.of(1000), List.of(1, 2, 3, 5))), PLANAR);
        LegendItemCollection legend = chart.getXYPlot().getLegendItems();
        List<java.awt.geom.Area> shapes = new java.util.ArrayList<>();
        for (int i = 3; i < 3 + methods.size(); i++) {
            shapes.add(new java.awt.geom.Area(legend.get(i).getShape()));
        }
        for (int a = 0; a < shapes.size(); a++) {
            for (int b = a + 1; b < shapes.size(); b++) {
                assertFalse(shapes.get(a).equals(shapes.get(b)), legend.get(3 + a).getLabel() + " and "
                        + legend.get(3 + b).getLabel() + " share a marker");
            }
        }
        XYDataset data = chart.getXYPlot().getDataset();
        java.util.Set<Double> atZero = new java.util.HashSet<>();
        int markers = 0;
        for (int s = 0; s < data.getSeriesCount(); s++) {
            for (int i = 0; i < data.getItemCount(s); i++) {
                if (data.getXValue(s, i) < 0.7) {
                    atZero.add(data.getXValue(s, i));
                    markers++;
                }
            }
        }
        assertEquals(5 * 3, markers, "five methods that do not execute, three arms");
        assertEquals(markers, atZero.size(), "each marker at 0 has its own place");
    }

    @Test
    void aMethodFarBelowTheOthers_isDrawnAtTheFloor_andTheLegendSaysSo() throws IOException {
        String rows = ComparisonFiguresTest.rows(List.of("nearest-neighbour", "closed-loop"), List.of(2, 3),
                List.of(1000), List.of(1, 3)) + "damped-least-squares,2,0,1000,0,7,5e-11\n"
                + "damped-least-squares,3,0,1000,0,7,6e-11\n";
        JFreeChart chart = AttemptsFigure.chart(rows(rows), PLANAR);
        double floor = Math.log10(ErrorScale.FLOOR_PERCENT);
        assertTrue(chart.getXYPlot().getRangeAxis().getLowerBound() > floor - 0.5,
                "the axis stops near the floor: " + chart.getXYPlot().getRangeAxis().getRange());
        LegendItemCollection legend = chart.getXYPlot().getLegendItems();
        assertTrue(legend.get(legend.getItemCount() - 1).getLabel().startsWith("mean below 0.00001 %"),
                legend.get(legend.getItemCount() - 1).getLabel());
    }

    @Test
    void errorsWithinADecade_areOnALinearAxisFromZero() throws IOException {
        JFreeChart chart = AttemptsFigure.chart(rows("closed-loop,2,1,1000,0,7,0.01\nclosed-loop,2,3,1000,0,7,0.005\n"),
                new ComparisonProtocol(Map.of()));
        assertFalse(chart.getXYPlot().getRangeAxis() instanceof LogScaleAxis);
        assertEquals(1.0, chart.getXYPlot().getDataset().getYValue(0, 0), 1e-12, "in percent");
        String subtitle = ((TextTitle) chart.getSubtitle(0)).getText();
        assertTrue(subtitle.startsWith("1000 learning situations; mean \u00b1 std over 1 episode per point"), subtitle);
        assertFalse(subtitle.contains("markers at 0"), subtitle);
        assertTrue(chart.getXYPlot().getDomainAxis().getLowerBound() > 0, "no room for a 0 without open-loop rows");
    }

    @Test
    void rowsOfOneAttemptCount_areRefused() throws IOException {
        List<ComparisonRow> rows = rows("closed-loop,2,1,1000,0,7,0.01\nnearest-neighbour,2,0,1000,0,7,0.01\n");
        assertFalse(AttemptsFigure.applies(rows));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> AttemptsFigure.chart(rows, PLANAR));
        assertTrue(e.getMessage().contains("two or more attempt counts"), e.getMessage());
    }
}
