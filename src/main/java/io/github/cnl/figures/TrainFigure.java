package io.github.cnl.figures;

import io.github.cnl.experiment.Columns;
import java.awt.Paint;
import java.awt.geom.Line2D;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.LegendItem;
import org.jfree.chart.LegendItemCollection;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.plot.CombinedRangeXYPlot;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYErrorRenderer;
import org.jfree.data.xy.YIntervalSeries;
import org.jfree.data.xy.YIntervalSeriesCollection;

/**
 * A comparison's {@code train.png}, its data efficiency: the mean goal error (% of the reach
 * diameter) against the number of learning situations on a logarithmic x axis, one panel per
 * number of joints side by side with a shared y axis (logarithmic when the means span a decade,
 * {@link ErrorScale}), one colour per method (and number of attempts, for methods that execute).
 */
final class TrainFigure {

    /** The file name. */
    static final String FILE = "train.png";
    /** Picture height in pixels. */
    static final int HEIGHT = 600;
    /** The narrowest picture, in pixels. */
    static final int MIN_WIDTH = 900;
    /** The width per panel beyond three panels, in pixels. */
    static final int PANEL_WIDTH = 300;

    private static final double X_MARGIN = 0.06;

    private TrainFigure() {
    }

    /**
     * @param rows a comparison's rows
     * @return whether they call for the figure: two or more learning-situation counts
     */
    static boolean applies(List<ComparisonRow> rows) {
        return ComparisonRow.trains(rows).size() >= 2;
    }

    /**
     * @param rows a comparison's rows
     * @return the picture's width: {@value #MIN_WIDTH} pixels, or {@value #PANEL_WIDTH} per panel
     *     when that is wider
     */
    static int width(List<ComparisonRow> rows) {
        return Math.min(PngFiles.MAX_SIDE, Math.max(MIN_WIDTH, PANEL_WIDTH * ComparisonRow.joints(rows).size()));
    }

    /**
     * @param rows a comparison's rows
     * @param protocol what the subtitle says of the task and goals
     * @return the figure
     * @throws IllegalArgumentException if the rows do not {@linkplain #applies apply}
     */
    static JFreeChart chart(List<ComparisonRow> rows, ComparisonProtocol protocol) {
        PngFiles.headless();
        if (!applies(rows)) {
            throw new IllegalArgumentException("the learning-situations figure needs rows of two or more train"
                    + " values, got " + ComparisonRow.trains(rows));
        }
        List<Double> joints = ComparisonRow.joints(rows);
        Map<ComparisonFigure.Line, Map<Double, Map<Double, List<Double>>>> lines = new TreeMap<>(
                ComparisonFigure.Line.ORDER);
        List<Double> means = new ArrayList<>();
        for (ComparisonRow r : rows) {
            lines.computeIfAbsent(new ComparisonFigure.Line(r.method(), r.attempts()), l -> new TreeMap<>())
                    .computeIfAbsent(r.joints(), n -> new TreeMap<>())
                    .computeIfAbsent(r.train(), t -> new ArrayList<>()).add(r.errorPercent());
        }
        lines.values().forEach(byJoints -> byJoints.values().forEach(byTrain -> byTrain.values()
                .forEach(v -> means.add(Spread.of(v).mean()))));
        ErrorScale scale = ErrorScale.fit(means);
        List<ComparisonFigure.Line> keys = List.copyOf(lines.keySet());
        List<YIntervalSeriesCollection> panels = new ArrayList<>();
        List<List<Integer>> colours = new ArrayList<>();
        int fewest = Integer.MAX_VALUE;
        int most = 0;
        for (double n : joints) {
            YIntervalSeriesCollection data = new YIntervalSeriesCollection();
            List<Integer> colourOf = new ArrayList<>();
            for (int l = 0; l < keys.size(); l++) {
                Map<Double, List<Double>> byTrain = lines.get(keys.get(l)).get(n);
                if (byTrain == null) {
                    continue;
                }
                String name = keys.get(l).label() + "/" + Columns.number(n);
                YIntervalSeries series = new YIntervalSeries(name, false, true);
                for (Map.Entry<Double, List<Double>> p : byTrain.entrySet()) {
                    Spread spread = Spread.of(p.getValue());
                    scale.add(series, Math.log10(p.getKey()), spread);
                    fewest = Math.min(fewest, spread.count());
                    most = Math.max(most, spread.count());
                }
                data.addSeries(series);
                colourOf.add(l);
            }
            panels.add(data);
            colours.add(colourOf);
        }
        String protocolText = protocol.describe(0);
        String subtitle = (protocolText.isEmpty() ? "" : protocolText + "; ")
                + ComparisonFigure.episodes(fewest, most)
                + "\nthe same goals for every method; a smaller training set is the start of a larger one";
        double[] trains = ComparisonRow.trains(rows).stream().mapToDouble(Double::doubleValue).toArray();
        return Drawing.render(panels, colours, keys.stream().map(ComparisonFigure.Line::label).toList(), joints,
                trains, scale, subtitle);
    }

    /** The panels, axes and legend; the only part that refers to JFreeChart's class hierarchy. */
    private static final class Drawing {

        private Drawing() {
        }

        static JFreeChart render(List<YIntervalSeriesCollection> panels, List<List<Integer>> colours,
                List<String> labels, List<Double> joints, double[] trains, ErrorScale scale, String subtitle) {
            NumberAxis yAxis = scale.axis();
            yAxis.setLowerMargin(0.05);
            yAxis.setUpperMargin(0.05);
            CombinedRangeXYPlot plot = new CombinedRangeXYPlot(yAxis);
            plot.setGap(12);
            double low = Math.log10(trains[0]);
            double high = Math.log10(trains[trains.length - 1]);
            double margin = Math.max(high - low, 0.1) * X_MARGIN;
            for (int p = 0; p < panels.size(); p++) {
                NumberAxis xAxis = LogScaleAxis.at("learning situations, " + Columns.describe("joints", joints.get(p)),
                        trains);
                xAxis.setAutoRange(false);
                xAxis.setRange(low - margin, high + margin);
                XYErrorRenderer renderer = scale.renderer(panels.get(p), 6);
                for (int s = 0; s < panels.get(p).getSeriesCount(); s++) {
                    int colour = colours.get(p).get(s);
                    renderer.setSeriesPaint(s, ChartStyle.color(colour));
                    renderer.setSeriesShape(s, ChartStyle.shape(colour));
                    renderer.setSeriesStroke(s, ChartStyle.line());
                }
                XYPlot panel = new XYPlot(panels.get(p), xAxis, null, renderer);
                ChartStyle.plot(panel);
                plot.add(panel);
            }
            LegendItemCollection legend = new LegendItemCollection();
            for (int l = 0; l < labels.size(); l++) {
                legend.add(item(labels.get(l), l));
            }
            if (scale.anyAtFloor()) {
                legend.add(ErrorScale.floorLegend());
            }
            plot.setFixedLegendItems(legend);
            JFreeChart chart = new JFreeChart("Goal error against learning situations", ChartStyle.TITLE, plot, true);
            return ChartStyle.apply(chart, subtitle);
        }

        private static LegendItem item(String label, int series) {
            Paint paint = ChartStyle.color(series);
            return new LegendItem(label, null, null, null, true, ChartStyle.shape(series), true, paint, false, paint,
                    ChartStyle.line(), true, new Line2D.Double(-10, 0, 10, 0), ChartStyle.line(), paint);
        }
    }
}
