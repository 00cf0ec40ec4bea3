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
import org.jfree.chart.plot.CombinedRangeXYPlot;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.title.TextTitle;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class TrainFigureTest {

    @TempDir
    Path dir;

    private List<ComparisonRow> rows(String rows) throws IOException {
        Path file = Files.writeString(dir.resolve("compare.csv"), "method,joints,attempts,train,episode,seed,mean_error\n"
                + rows);
        return ComparisonRow.read(CsvTable.read(file));
    }

    @Test
    void onePanelPerArm_oneColourPerMethod_learningSituationsOnALogAxis() throws IOException {
        List<ComparisonRow> rows = rows(ComparisonFiguresTest.rows(List.of("nearest-neighbour", "learner", "jacobian"),
                List.of(3, 6, 30), List.of(250, 500, 1000, 2000, 3000), List.of()));
        JFreeChart chart = TrainFigure.chart(rows, new ComparisonProtocol(Map.of("task", "spatial", "goals", "area")));
        CombinedRangeXYPlot plot = assertInstanceOf(CombinedRangeXYPlot.class, chart.getPlot());
        @SuppressWarnings("unchecked")
        List<XYPlot> panels = plot.getSubplots();
        assertEquals(3, panels.size());
        assertEquals("learning situations, 30 joints", panels.get(2).getDomainAxis().getLabel());
        for (XYPlot panel : panels) {
            assertEquals(3, panel.getDataset().getSeriesCount());
            assertEquals(Math.log10(250), panel.getDataset().getXValue(0, 0), 1e-12);
            assertEquals(Math.log10(3000), panel.getDataset().getXValue(0, 4), 1e-12);
            assertEquals(panels.get(0).getRenderer().getSeriesPaint(2), panel.getRenderer().getSeriesPaint(2),
                    "a method has the same colour in every panel");
        }
        assertEquals(List.of("nearest neighbour (the data only)", "cnl, the paper's exploitation",
                "cnl, Jacobian exploitation"), labels(plot));
        String subtitle = ((TextTitle) chart.getSubtitle(0)).getText();
        assertTrue(subtitle.startsWith("3-D arm, goals uniform in the reachable volume; mean \u00b1 std over 2"), subtitle);
        assertFalse(subtitle.contains("1000 learning situations"), subtitle);
    }

    @Test
    void closedLoopAttempts_areLinesOfTheirOwn_andAMissingArmIsAMissingLine() throws IOException {
        List<ComparisonRow> rows = rows(ComparisonFiguresTest.rows(List.of("closed-loop"), List.of(2), List.of(250, 1000),
                List.of(1, 3)) + "jacobian,3,0,250,0,7,0.01\njacobian,3,0,1000,0,7,0.005\n");
        CombinedRangeXYPlot plot = (CombinedRangeXYPlot) TrainFigure.chart(rows, new ComparisonProtocol(Map.of()))
                .getPlot();
        assertEquals(List.of("cnl, Jacobian exploitation", "cnl, closed loop, after 1 attempt",
                "cnl, closed loop, after 3 attempts"), labels(plot));
        @SuppressWarnings("unchecked")
        List<XYPlot> panels = plot.getSubplots();
        assertEquals(2, panels.get(0).getDataset().getSeriesCount());
        assertEquals(1, panels.get(1).getDataset().getSeriesCount());
        assertEquals(ChartStyle.color(0), panels.get(1).getRenderer().getSeriesPaint(0));
        assertEquals(ChartStyle.color(2), panels.get(0).getRenderer().getSeriesPaint(1));
    }

    @Test
    void rowsOfOneTrainCount_areRefused() throws IOException {
        List<ComparisonRow> rows = rows("jacobian,3,0,1000,0,7,0.01\n");
        assertFalse(TrainFigure.applies(rows));
        assertThrows(IllegalArgumentException.class, () -> TrainFigure.chart(rows, new ComparisonProtocol(Map.of())));
    }

    private static List<String> labels(CombinedRangeXYPlot plot) {
        List<String> labels = new java.util.ArrayList<>();
        for (int i = 0; i < plot.getLegendItems().getItemCount(); i++) {
            labels.add(plot.getLegendItems().get(i).getLabel());
        }
        return labels;
    }
}
