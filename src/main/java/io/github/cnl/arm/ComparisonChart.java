package io.github.cnl.arm;

import java.awt.BasicStroke;
import java.awt.Color;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYErrorRenderer;
import org.jfree.data.xy.YIntervalSeries;
import org.jfree.data.xy.YIntervalSeriesCollection;

/**
 * Draws the comparison: the mean goal error E_T in percent of the reachable diameter against the
 * number of joints, one line per method, with error bars of one sample standard deviation of the
 * experiences' mean errors. Needs JFreeChart (an optional dependency) and works headless.
 */
public final class ComparisonChart {

    /** The default image width in pixels. */
    public static final int WIDTH = 900;
    /** The default image height in pixels. */
    public static final int HEIGHT = 560;

    /** Line colours, one per method in order, repeated past the last. */
    private static final Color[] PALETTE = {new Color(0x1f77b4), new Color(0xd62728), new Color(0x2ca02c),
        new Color(0xff7f0e), new Color(0x9467bd), new Color(0x8c564b), new Color(0x17becf)};

    private ComparisonChart() {
    }

    /**
     * @param results the rows of a comparison, at least one
     * @return the chart
     * @throws IllegalArgumentException if there is no row
     */
    public static JFreeChart chart(List<ComparisonResult> results) {
        Objects.requireNonNull(results, "results");
        if (results.isEmpty()) {
            throw new IllegalArgumentException("results must hold >= 1 row, got 0");
        }
        Map<String, Map<Integer, List<Double>>> byMethod = new LinkedHashMap<>();
        for (ComparisonResult r : results) {
            byMethod.computeIfAbsent(r.method(), m -> new TreeMap<>())
                    .computeIfAbsent(r.joints(), n -> new ArrayList<>()).add(r.meanError() * 100);
        }
        YIntervalSeriesCollection data = new YIntervalSeriesCollection();
        byMethod.forEach((method, byJoints) -> {
            YIntervalSeries series = new YIntervalSeries(method);
            byJoints.forEach((n, errors) -> {
                double[] values = errors.stream().mapToDouble(Double::doubleValue).toArray();
                SampleSummary summary = SampleSummary.of(values);
                series.add(n, summary.mean(), summary.mean() - summary.std(), summary.mean() + summary.std());
            });
            data.addSeries(series);
        });
        NumberAxis x = new NumberAxis("joints");
        x.setStandardTickUnits(NumberAxis.createIntegerTickUnits());
        x.setAutoRangeIncludesZero(false);
        x.setLowerMargin(0.05);
        x.setUpperMargin(0.05);
        NumberAxis y = new NumberAxis("goal error E_T (% of the reachable diameter)");
        y.setAutoRangeIncludesZero(true);
        XYErrorRenderer renderer = new XYErrorRenderer();
        renderer.setDrawXError(false);
        renderer.setDefaultLinesVisible(true);
        renderer.setDefaultShapesVisible(true);
        renderer.setCapLength(6);
        for (int s = 0; s < data.getSeriesCount(); s++) {
            renderer.setSeriesStroke(s, new BasicStroke(2f));
            renderer.setSeriesPaint(s, PALETTE[s % PALETTE.length]);
            renderer.setSeriesLinesVisible(s, true);
        }
        XYPlot plot = new XYPlot(data, x, y, renderer);
        plot.setBackgroundPaint(Color.WHITE);
        plot.setDomainGridlinePaint(Color.LIGHT_GRAY);
        plot.setRangeGridlinePaint(Color.LIGHT_GRAY);
        JFreeChart chart = new JFreeChart("Inverse kinematics: goal error by method", JFreeChart.DEFAULT_TITLE_FONT,
                plot, true);
        chart.setBackgroundPaint(Color.WHITE);
        return chart;
    }

    /**
     * Writes the chart as a PNG of {@value #WIDTH}×{@value #HEIGHT} pixels, replacing the file.
     *
     * @param results the rows of a comparison, at least one
     * @param file the PNG file
     * @throws IOException if the file cannot be written
     */
    public static void write(List<ComparisonResult> results, Path file) throws IOException {
        Objects.requireNonNull(file, "file");
        ChartUtils.saveChartAsPNG(file.toFile(), chart(results), WIDTH, HEIGHT);
    }
}
