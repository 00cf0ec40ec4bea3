package io.github.cnl.figures;

import io.github.cnl.experiment.Columns;
import io.github.cnl.experiment.CsvTable;
import io.github.cnl.experiment.SweepCells;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import java.util.StringJoiner;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYErrorRenderer;
import org.jfree.data.xy.YIntervalSeries;
import org.jfree.data.xy.YIntervalSeriesCollection;

/**
 * A line plot of a sweep: the per-cell mean of an outcome column (by default the goal error, in
 * percent of the reachable diameter) against a column, one series per value of another column,
 * with error bars of one sample standard deviation over the cell's episodes.
 *
 * <p>The cells are the distinct combinations of the parameter columns of {@code episodes.csv}
 * (joints, arm_length, precision, neighborhood, error_margin, endogenous_weight, train, exploit,
 * goals). The x column may be a parameter (each point at the cell's value) or an outcome such as
 * {@code mean_neighborhood} (each point at the cell's mean). Within a series the points are joined in
 * the order of the {@linkplain Builder#orderBy order column}. When the selected cells differ in a
 * parameter other than x, series and order, the series are split by it too, so no two cells fall
 * silently on one point.
 *
 * <p>A title may hold {@value #SERIES_PLACEHOLDER}, replaced by the series actually drawn (e.g. "2,
 * 3 and 6 joints", or "3 joints" for a sweep that has only those). An outcome spread over decades
 * (neighbourhood sizes, endogenous situations) reads better on a {@linkplain Builder#logX()
 * logarithmic x axis of 1 + x}, which keeps 0 on the axis. Both axes have margins, so a marker at
 * the lowest or highest value is drawn whole.
 *
 * <pre>{@code
 * SweepFigure.builder("neighborhood", "joints").where("precision", 0.03).build()
 *     .write(sweepDir.resolve("episodes.csv"), out.resolve("error-vs-kN.png"));
 * }</pre>
 */
final class SweepFigure {

    /** Default picture width in pixels. */
    public static final int DEFAULT_WIDTH = 900;
    /** Default picture height in pixels. */
    public static final int DEFAULT_HEIGHT = 600;

    /** In a title, the list of the series drawn. */
    public static final String SERIES_PLACEHOLDER = "{series}";

    /** A parameter on x with at most this many values gets a tick at each value. */
    private static final int MAX_VALUE_TICKS = 12;
    /** Space left on each side of the data, as a fraction of the axis length. */
    private static final double AXIS_MARGIN = 0.03;

    private final String x;
    private final String series;
    private final String y;
    private final String order;
    private final Map<String, List<Object>> filters;
    private final String title;
    private final String subtitle;
    private final String xLabel;
    private final String yLabel;
    private final double yScale;
    private final double dodge;
    private final boolean logX;
    private final int minimumXValues;
    private final int width;
    private final int height;

    private SweepFigure(Builder b) {
        x = b.x;
        series = b.series;
        y = b.y;
        order = b.order == null ? b.x : b.order;
        filters = Map.copyOf(b.filters);
        title = b.title == null ? defaultTitle(y, x) : b.title;
        subtitle = b.subtitle;
        String label = b.xLabel == null ? Columns.axisLabel(x) : b.xLabel;
        xLabel = b.logX ? label + ", logarithmic axis" : label;
        yLabel = b.yLabel == null ? Columns.axisLabel(y) : b.yLabel;
        yScale = Double.isNaN(b.yScale) ? Columns.scale(y) : b.yScale;
        dodge = b.dodge;
        logX = b.logX;
        minimumXValues = b.minimumXValues;
        width = b.width;
        height = b.height;
    }

    private static String defaultTitle(String yColumn, String xColumn) {
        String yWords = words(yColumn);
        return Character.toUpperCase(yWords.charAt(0)) + yWords.substring(1) + " against " + words(xColumn);
    }

    /** A column's axis label without its unit in parentheses. */
    private static String words(String column) {
        return Columns.axisLabel(column).replaceFirst(" \\(.*\\)$", "");
    }

    /**
     * @param xColumn the column on the x axis (a parameter, or an outcome averaged per cell)
     * @param seriesColumn the parameter column that splits the series
     * @return a builder with the defaults: y = mean_error in percent, order = x, no filter
     * @throws IllegalStateException if JFreeChart is not on the class path (the message names the artifact)
     */
    public static Builder builder(String xColumn, String seriesColumn) {
        JFreeChartCheck.require();
        return new Builder(xColumn, seriesColumn);
    }

    /** @return the picture width in pixels */
    public int width() {
        return width;
    }

    /** @return the picture height in pixels */
    public int height() {
        return height;
    }

    /**
     * Reads episodes and writes the figure, unless no cell passes the filters.
     *
     * @param episodesCsv an episodes.csv file (columns in any order)
     * @param png the PNG to write (parent folders are created; an existing file is replaced)
     * @return {@code png} if written, empty if no episode passes the filters or the cells have fewer
     *     distinct x values than {@linkplain Builder#minimumXValues(int) required}
     * @throws IllegalArgumentException if the file does not exist, is malformed or lacks a column
     *     the figure needs
     * @throws IOException if reading or writing fails
     */
    public Optional<Path> write(Path episodesCsv, Path png) throws IOException {
        Objects.requireNonNull(png, "png");
        return write(CsvTable.read(episodesCsv), png);
    }

    Optional<Path> write(CsvTable table, Path png) throws IOException {
        Optional<JFreeChart> chart = chart(table);
        if (chart.isEmpty()) {
            return Optional.empty();
        }
        return Optional.of(PngFiles.save(chart.get(), width, height, png));
    }

    /**
     * @param table episodes
     * @return the chart, or empty if no cell passes the filters or there are too few x values
     */
    Optional<JFreeChart> chart(CsvTable table) {
        PngFiles.headless();
        Set<String> needed = new LinkedHashSet<>(List.of(x, series, y, order));
        needed.addAll(filters.keySet());
        table.require(needed);
        List<SweepCells.Cell> cells = selected(table);
        if (cells.isEmpty() || cells.stream().mapToDouble(c -> value(c, x)).distinct().count() < minimumXValues) {
            return Optional.empty();
        }
        List<String> splitters = splitters(cells);
        Map<String, List<SweepCells.Cell>> bySeries = new LinkedHashMap<>();
        cells.stream()
                .sorted(Comparator.comparing((SweepCells.Cell c) -> c.parameters().get(series), SweepFigure::compare))
                .forEach(c -> bySeries.computeIfAbsent(seriesName(c, splitters), k -> new ArrayList<>()).add(c));
        YIntervalSeriesCollection data = new YIntervalSeriesCollection();
        int index = 0;
        for (Map.Entry<String, List<SweepCells.Cell>> e : bySeries.entrySet()) {
            double offset = (index - (bySeries.size() - 1) / 2.0) * dodge;
            data.addSeries(series(e.getKey(), e.getValue(), offset));
            index++;
        }
        double[] xValues = cells.stream().mapToDouble(c -> value(c, x)).distinct().sorted().toArray();
        String heading = title.replace(SERIES_PLACEHOLDER, seriesList(cells));
        return Optional.of(render(heading, data, xValues, subtitle == null ? automaticSubtitle(cells) : subtitle));
    }

    /** The series column's values among the cells, in words: "2, 3 and 6 joints", "ρ = 1 % and ρ = 3 %". */
    private String seriesList(List<SweepCells.Cell> cells) {
        List<Object> values = cells.stream().map(c -> c.parameters().get(series)).distinct()
                .sorted(SweepFigure::compare).toList();
        boolean joints = series.equals("joints") && values.stream().allMatch(v -> v instanceof Double);
        List<String> words = values.stream()
                .map(v -> joints ? Columns.number((Double) v) : Columns.describe(series, v)).toList();
        StringBuilder list = new StringBuilder();
        for (int i = 0; i < words.size(); i++) {
            if (i > 0) {
                list.append(i == words.size() - 1 ? " and " : ", ");
            }
            list.append(words.get(i));
        }
        if (joints) {
            list.append(values.size() == 1 && (Double) values.get(0) == 1 ? " joint" : " joints");
        }
        return list.toString();
    }

    private List<SweepCells.Cell> selected(CsvTable table) {
        List<SweepCells.Cell> cells = new ArrayList<>();
        for (SweepCells.Cell cell : SweepCells.of(table)) {
            boolean keep = filters.entrySet().stream()
                    .allMatch(f -> f.getValue().stream().anyMatch(v -> cell.matches(f.getKey(), v)));
            if (keep) {
                cells.add(cell);
            }
        }
        return cells;
    }

    /** Parameters other than x, series and order that vary among the selected cells. */
    private List<String> splitters(List<SweepCells.Cell> cells) {
        List<String> varying = new ArrayList<>();
        for (String column : cells.get(0).parameters().keySet()) {
            if (column.equals(x) || column.equals(series) || column.equals(order)) {
                continue;
            }
            if (cells.stream().map(c -> c.parameters().get(column)).distinct().count() > 1) {
                varying.add(column);
            }
        }
        return varying;
    }

    private String seriesName(SweepCells.Cell cell, List<String> splitters) {
        StringJoiner name = new StringJoiner(", ");
        name.add(describe(cell, series));
        splitters.forEach(column -> name.add(describe(cell, column)));
        return name.toString();
    }

    private static String describe(SweepCells.Cell cell, String column) {
        Object value = cell.parameters().get(column);
        return value == null ? column + " (outcome)" : Columns.describe(column, value);
    }

    private YIntervalSeries series(String name, List<SweepCells.Cell> cells, double offset) {
        List<SweepCells.Cell> ordered = new ArrayList<>(cells);
        ordered.sort(Comparator.comparingDouble(c -> value(c, order)));
        YIntervalSeries s = new YIntervalSeries(name, false, true);
        for (SweepCells.Cell cell : ordered) {
            double mean = cell.mean(y) * yScale;
            double std = cell.std(y) * yScale;
            s.add(position(value(cell, x)) + offset, mean, mean - std, mean + std);
        }
        return s;
    }

    /** Where a value of x is drawn: itself, or log10(1 + x) on a logarithmic axis. */
    private double position(double value) {
        if (!logX) {
            return value;
        }
        if (!(value >= 0)) {
            throw new IllegalArgumentException("column '" + x + "' must be >= 0 on a logarithmic axis, got " + value);
        }
        return Math.log10(1 + value);
    }

    /** A parameter's value in the cell, or the cell's mean of an outcome column. */
    private static double value(SweepCells.Cell cell, String column) {
        Object p = cell.parameters().get(column);
        if (p instanceof Double d) {
            return d;
        }
        if (p != null) {
            throw new IllegalArgumentException("column '" + column + "' holds words (" + p
                    + "); it can split series but not place points");
        }
        return cell.mean(column);
    }

    private String automaticSubtitle(List<SweepCells.Cell> cells) {
        StringJoiner text = new StringJoiner("; ");
        for (String column : List.of("train", "exploit")) {
            List<Object> values = cells.stream().map(c -> c.parameters().get(column)).distinct().toList();
            if (values.size() == 1 && values.get(0) != null) {
                text.add(Columns.describe(column, values.get(0)));
            }
        }
        int fewest = cells.stream().mapToInt(SweepCells.Cell::episodes).min().orElse(0);
        int most = cells.stream().mapToInt(SweepCells.Cell::episodes).max().orElse(0);
        String episodes = fewest == most ? Integer.toString(most) : fewest + " to " + most;
        text.add("mean \u00b1 std over " + episodes + (most == 1 ? " episode" : " episodes"));
        for (String column : filters.keySet().stream().sorted().toList()) {
            if (column.equals(series) || column.equals(x)) {
                continue;
            }
            List<Object> values = cells.stream().map(c -> c.parameters().get(column)).distinct().toList();
            if (values.size() == 1 && values.get(0) != null) {
                text.add(Columns.describe(column, values.get(0)));
            }
        }
        return text.toString();
    }

    private JFreeChart render(String heading, YIntervalSeriesCollection data, double[] xValues, String sub) {
        return new Drawing().render(heading, data, xValues, sub);
    }

    /**
     * The axes, renderer and chart. Only this nested class refers to JFreeChart's class hierarchy, so the enclosing class
     * loads without JFreeChart and its entry points can say what is missing ({@link JFreeChartCheck}).
     */
    private final class Drawing {

        JFreeChart render(String heading, YIntervalSeriesCollection data, double[] xValues, String sub) {
            boolean parameter = SweepCells.CELL_COLUMNS.contains(x);
            NumberAxis xAxis;
            if (logX) {
                xAxis = new LogOnePlusAxis(xLabel);
            } else if (parameter && xValues.length <= MAX_VALUE_TICKS) {
                xAxis = new ValueTicksAxis(xLabel, xValues);
            } else {
                xAxis = new NumberAxis(xLabel);
            }
            xAxis.setAutoRangeIncludesZero(false);
            if (!logX && parameter && integral(data)) {
                xAxis.setStandardTickUnits(NumberAxis.createIntegerTickUnits());
            }
            NumberAxis yAxis = new NumberAxis(yLabel);
            yAxis.setAutoRangeIncludesZero(true);
            ChartStyle.margins(AXIS_MARGIN, xAxis, yAxis);
            XYErrorRenderer renderer = ChartStyle.errorBars(8, data.getSeriesCount());
            XYPlot plot = new XYPlot(data, xAxis, yAxis, renderer);
            plot.setOrientation(PlotOrientation.VERTICAL);
            JFreeChart chart = new JFreeChart(heading, ChartStyle.TITLE, plot, true);
            return ChartStyle.apply(chart, sub);
        }

        private boolean integral(YIntervalSeriesCollection data) {
            if (dodge != 0) {
                return true;
            }
            for (int s = 0; s < data.getSeriesCount(); s++) {
                for (int i = 0; i < data.getItemCount(s); i++) {
                    double v = data.getXValue(s, i);
                    if (v != Math.rint(v)) {
                        return false;
                    }
                }
            }
            return true;
        }
    }

    @SuppressWarnings({"unchecked", "rawtypes"})
    private static int compare(Object a, Object b) {
        if (a == null || b == null) {
            return 0;
        }
        return ((Comparable) a).compareTo(b);
    }

    /** Builds a {@link SweepFigure}; every setter checks its argument at once. */
    static final class Builder {

        private final String x;
        private final String series;
        private String y = "mean_error";
        private String order;
        private final Map<String, List<Object>> filters = new LinkedHashMap<>();
        private String title;
        private String subtitle;
        private String xLabel;
        private String yLabel;
        private double yScale = Double.NaN;
        private double dodge;
        private boolean logX;
        private int minimumXValues = 1;
        private int width = DEFAULT_WIDTH;
        private int height = DEFAULT_HEIGHT;

        private Builder(String x, String series) {
            this.x = column(x, "xColumn");
            this.series = column(series, "seriesColumn");
            if (!SweepCells.CELL_COLUMNS.contains(series)) {
                throw new IllegalArgumentException("seriesColumn must be a parameter column "
                        + SweepCells.CELL_COLUMNS + ", got '" + series + "'");
            }
        }

        private static String column(String name, String what) {
            Objects.requireNonNull(name, what);
            if (name.isBlank() || name.contains(",")) {
                throw new IllegalArgumentException(what + " must be a column name (not blank, no comma), got '" + name + "'");
            }
            return name;
        }

        /**
         * @param column the numeric outcome column averaged per cell on the y axis
         * @return this builder
         */
        public Builder y(String column) {
            y = column(column, "yColumn");
            return this;
        }

        /**
         * @param column the column (parameter, or outcome averaged per cell) whose value orders the
         *     points joined within a series; x by default
         * @return this builder
         */
        public Builder orderBy(String column) {
            order = column(column, "orderColumn");
            return this;
        }

        /**
         * Keeps only cells whose numeric parameter equals one of the values (within a relative 1e-9).
         * Calling it again for the same column replaces the earlier values.
         *
         * @param column a numeric parameter column
         * @param values the accepted values, at least one, all finite
         * @return this builder
         */
        public Builder where(String column, double... values) {
            column(column, "filter column");
            if (values.length == 0) {
                throw new IllegalArgumentException("where(" + column + ") needs at least one value, got none");
            }
            List<Object> accepted = new ArrayList<>();
            for (double v : values) {
                if (!Double.isFinite(v)) {
                    throw new IllegalArgumentException("where(" + column + ") values must be finite, got " + v);
                }
                accepted.add(v);
            }
            filters.put(column, List.copyOf(accepted));
            return this;
        }

        /**
         * Keeps only cells whose word parameter (e.g. goals) equals the value.
         *
         * @param column a word parameter column
         * @param value the accepted value
         * @return this builder
         */
        public Builder where(String column, String value) {
            column(column, "filter column");
            filters.put(column, List.of(Objects.requireNonNull(value, "value")));
            return this;
        }

        /**
         * @param text the title, where {@value SweepFigure#SERIES_PLACEHOLDER} stands for the series
         *     drawn; by default built from the column names
         * @return this builder
         */
        public Builder title(String text) {
            title = Objects.requireNonNull(text, "title");
            return this;
        }

        /**
         * @param text the line under the title; by default the protocol (cycles, episodes, filters)
         * @return this builder
         */
        public Builder subtitle(String text) {
            subtitle = Objects.requireNonNull(text, "subtitle");
            return this;
        }

        /**
         * @param text the x axis label; by default the column's name in words with its unit
         * @return this builder
         */
        public Builder xLabel(String text) {
            xLabel = Objects.requireNonNull(text, "xLabel");
            return this;
        }

        /**
         * @param text the y axis label; by default the column's name in words with its unit
         * @return this builder
         */
        public Builder yLabel(String text) {
            yLabel = Objects.requireNonNull(text, "yLabel");
            return this;
        }

        /**
         * @param factor multiplies the y values; by default 100 for goal errors (percent), 1 otherwise
         * @return this builder
         */
        public Builder yScale(double factor) {
            yScale = FigureArguments.positive(factor, "yScale");
            return this;
        }

        /**
         * @param offset shifts series {@code i} of {@code k} by {@code (i - (k - 1) / 2) * offset} on
         *     x so that error bars at one x do not overlap; 0 (the default) for none
         * @return this builder
         */
        public Builder dodge(double offset) {
            if (!(offset >= 0) || !Double.isFinite(offset)) {
                throw new IllegalArgumentException("dodge must be finite and >= 0, got " + offset);
            }
            dodge = offset;
            return this;
        }

        /**
         * Draws x on a logarithmic axis of 1 + x (0 stays on the axis; ticks are labelled with x
         * itself), for outcomes that span decades. x must then be &ge; 0 in every cell drawn.
         *
         * @return this builder
         */
        public Builder logX() {
            logX = true;
            return this;
        }

        /**
         * @param count the fewest distinct x values worth a figure, at least 1 (the default); with
         *     fewer the figure is not written (a line through one point says nothing)
         * @return this builder
         */
        public Builder minimumXValues(int count) {
            if (count < 1) {
                throw new IllegalArgumentException("minimumXValues must be >= 1, got " + count);
            }
            minimumXValues = count;
            return this;
        }

        /**
         * @param pixelsWide picture width, in [100, 10000]
         * @param pixelsHigh picture height, in [100, 10000]
         * @return this builder
         */
        public Builder size(int pixelsWide, int pixelsHigh) {
            PngFiles.checkSize(pixelsWide, pixelsHigh);
            width = pixelsWide;
            height = pixelsHigh;
            return this;
        }

        /** @return the figure */
        public SweepFigure build() {
            return new SweepFigure(this);
        }
    }
}
