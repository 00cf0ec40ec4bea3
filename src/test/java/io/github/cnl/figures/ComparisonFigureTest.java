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
import java.util.List;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.title.TextTitle;
import org.jfree.data.xy.YIntervalSeriesCollection;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ComparisonFigureTest {

    @TempDir
    Path dir;

    private static final String HEADER = "method,joints,episode,seed,mean_error,median_error,std_error,train_s,query_ms\n";

    private CsvTable table(String header, String rows) throws IOException {
        Path file = dir.resolve("compare.csv");
        Files.writeString(file, header + rows);
        return CsvTable.read(file);
    }

    private static List<String> keys(JFreeChart chart) {
        YIntervalSeriesCollection d = (YIntervalSeriesCollection) chart.getXYPlot().getDataset();
        List<String> keys = new ArrayList<>();
        for (int s = 0; s < d.getSeriesCount(); s++) {
            keys.add(d.getSeriesKey(s).toString());
        }
        return keys;
    }

    @Test
    void chart_humanLabelsInAFixedOrder_errorsInPercent_andASubtitle() throws IOException {
        CsvTable t = table(HEADER, "damped-least-squares,2,0,1,0.0,0,0,0,0\n"
                + "learner-kN-best,2,0,1,0.012,0,0,0,0\nlearner-kN-best,2,1,2,0.014,0,0,0,0\n"
                + "learner-kN0,2,0,1,0.015,0,0,0,0\nlearner-kN0,2,1,2,0.016,0,0,0,0\n"
                + "nearest-neighbour,2,0,1,0.0155,0,0,0,0\nnearest-neighbour,2,1,2,0.0155,0,0,0,0\n"
                + "my-method,2,0,1,0.02,0,0,0,0\n");
        JFreeChart chart = ComparisonFigure.chart(t);
        assertEquals(List.of("nearest neighbour (the data only)", "cnl without cooperation (k_N = 0)",
                "cnl with cooperation (best k_N per arm)", "damped least squares (needs the arm's model)", "my method"),
                keys(chart));
        YIntervalSeriesCollection d = (YIntervalSeriesCollection) chart.getXYPlot().getDataset();
        assertEquals(1.3, d.getYValue(2, 0), 1e-12, "mean of 1.2 % and 1.4 %");
        assertEquals("mean goal error (% of the reach diameter 2L)", chart.getXYPlot().getRangeAxis().getLabel());
        String subtitle = ((TextTitle) chart.getSubtitle(0)).getText();
        assertTrue(subtitle.contains("1 to 2 episodes per point") && subtitle.contains("same postures"), subtitle);
        assertTrue(chart.getXYPlot().getRangeAxis().getLowerBound() < 0, "room under an error of 0");
    }

    @Test
    void chart_rowsWithAttempts_oneLinePerNumberOfAttempts() throws IOException {
        CsvTable t = table("method,joints,episode,attempts,mean_error\n", "closed-loop,2,0,1,0.01\n"
                + "closed-loop,2,0,3,0.001\nnearest-neighbour,2,0,0,0.015\n");
        assertEquals(List.of("nearest neighbour (the data only)", "cnl, closed loop, after 1 attempt",
                "cnl, closed loop, after 3 attempts"), keys(ComparisonFigure.chart(t)));
    }

    @Test
    void chart_severalTrainCounts_drawsTheDefaultOnly_andSaysSo() throws IOException {
        CsvTable t = table("method,joints,attempts,train,episode,mean_error\n", "jacobian,2,0,250,0,0.01\n"
                + "jacobian,2,0,1000,0,0.002\njacobian,2,0,3000,0,0.001\n");
        JFreeChart chart = ComparisonFigure.chart(t);
        YIntervalSeriesCollection d = (YIntervalSeriesCollection) chart.getXYPlot().getDataset();
        assertEquals(1, d.getItemCount(0));
        assertEquals(0.2, d.getYValue(0, 0), 1e-12, "the row of 1000 learning situations");
        String subtitle = ((TextTitle) chart.getSubtitle(0)).getText();
        assertTrue(subtitle.contains("at 1000 learning situations only; the rows also hold 250, 3000"), subtitle);
        t = table("method,joints,attempts,train,episode,mean_error\n", "jacobian,2,0,250,0,0.01\njacobian,2,0,500,0,0.004\n");
        d = (YIntervalSeriesCollection) ComparisonFigure.chart(t).getXYPlot().getDataset();
        assertEquals(0.4, d.getYValue(0, 0), 1e-12, "without 1000, the largest count");
        t = table("method,joints,attempts,train,episode,mean_error\n", "jacobian,2,0,250,0,0.01\n");
        subtitle = ((TextTitle) ComparisonFigure.chart(t).getSubtitle(0)).getText();
        assertFalse(subtitle.contains("the rows also hold"), "one count: no note, " + subtitle);
        assertTrue(subtitle.startsWith("250 learning situations\n"), "one count: stated, " + subtitle);
    }

    @Test
    void chart_withThePlanBeside_namesTheTaskAndTheGoalsInTheSubtitle() throws IOException {
        table(HEADER, "nearest-neighbour,3,0,1,0.045,0,0,0,0\n");
        Files.writeString(dir.resolve("plan.txt"), "# a plan\ntask=spatial\nexploit=200\ngoals=area\n");
        List<ComparisonRow> rows = ComparisonRow.read(CsvTable.read(dir.resolve("compare.csv")));
        JFreeChart chart = ComparisonFigure.chart(rows, ComparisonProtocol.beside(dir.resolve("compare.csv")));
        String subtitle = ((TextTitle) chart.getSubtitle(0)).getText();
        assertTrue(subtitle.startsWith("3-D arm, 200 goals uniform in the reachable volume\n"), subtitle);
        subtitle = ((TextTitle) ComparisonFigure.chart(rows).getSubtitle(0)).getText();
        assertFalse(subtitle.contains("arm"), "without a plan nothing is said of the task: " + subtitle);
    }

    @Test
    void write_pngOfTheFiguresSize() throws IOException {
        table(HEADER, "nearest-neighbour,2,0,1,0.0155,0,0,0,0\nnearest-neighbour,3,0,1,0.014,0,0,0,0\n");
        Path png = ComparisonFigure.write(dir.resolve("compare.csv"), dir.resolve("out/compare.png"));
        PngAssert.assertPicture(png, ComparisonFigure.WIDTH, ComparisonFigure.HEIGHT, 10);
    }

    @Test
    void badFiles_areRefusedNamingWhatIsWrong() throws IOException {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ComparisonFigure.chart(table("method,joints,episode\n", "nearest-neighbour,2,0\n")));
        assertTrue(e.getMessage().contains("mean_error"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> ComparisonFigure.chart(table(HEADER, "")));
        assertTrue(e.getMessage().contains("no row"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class,
                () -> ComparisonFigure.chart(table(HEADER, "nearest-neighbour,two,0,1,0.01,0,0,0,0\n")));
        assertTrue(e.getMessage().contains("joints"), e.getMessage());
    }
}
