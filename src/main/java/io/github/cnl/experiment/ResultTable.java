package io.github.cnl.experiment;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Function;

/**
 * The tables the command line prints, from rows with a {@code mean_error} metric: goal errors in
 * percent of the reachable zone's diameter (the CSV files keep fractions), counts as means.
 */
public final class ResultTable {

    private ResultTable() {
    }

    /**
     * One line per episode of one cell, then their mean and sample standard deviation.
     *
     * @param rows the episodes, at least one, all of one cell
     * @return the table
     * @throws IllegalArgumentException if rows is empty or mixes cells
     */
    public static String episodes(List<Row> rows) {
        if (rows.isEmpty()) {
            throw new IllegalArgumentException("rows must hold at least one row, got 0");
        }
        TextTable table = new TextTable(List.of("episode", "seed", "error %", "median %", "std %", "contexts",
                "endo kept", "neighbours", "learn s", "exploit s"));
        for (Row r : rows) {
            table.add(List.of(Integer.toString(r.episode()), Long.toString(r.seed()), percent(r.get("mean_error")),
                    percent(r.get("median_error")), percent(r.get("std_error")), count(r.get("contexts")),
                    count(r.get("endogenous_kept")), fixed(r.get("mean_neighborhood"), 2),
                    fixed(r.get("learning_s"), 2), fixed(r.get("exploitation_s"), 3)));
        }
        CellSummary s = CellSummary.of(rows.get(0).cell(), rows);
        table.add(statistics(s, "mean", MeanStd::mean));
        table.add(statistics(s, "std", MeanStd::std));
        return table.render();
    }

    private static List<String> statistics(CellSummary s, String label, Function<MeanStd, Double> which) {
        return List.of(label, "", percent(which.apply(s.metric("mean_error"))),
                percent(which.apply(s.metric("median_error"))), percent(which.apply(s.metric("std_error"))),
                fixed(which.apply(s.metric("contexts")), 1), fixed(which.apply(s.metric("endogenous_kept")), 1),
                fixed(which.apply(s.metric("mean_neighborhood")), 2), fixed(which.apply(s.metric("learning_s")), 2),
                fixed(which.apply(s.metric("exploitation_s")), 3));
    }

    /** Metrics shown as means after the error, when the schema has them: name, header, decimals. */
    private static final List<List<String>> MEANS = List.of(List.of("contexts", "contexts", "1"),
            List.of("endogenous_kept", "endo kept", "1"), List.of("mean_neighborhood", "neighbours", "2"),
            List.of("learning_s", "learn s", "2"), List.of("train_s", "train s", "3"),
            List.of("query_ms", "query ms", "3"));

    /** Columns always shown, when the schema has them. */
    private static final List<String> ALWAYS = List.of("method", "joints", "precision", "neighborhood");

    /**
     * One line per cell: the method, joints, ρ and k_N columns the schema has, any other column
     * whose value varies, the number of episodes, the goal error's mean and standard deviation over
     * them, and mean counts and times.
     *
     * @param summaries the cells, all of one schema
     * @return the table (an empty string if there is no cell)
     */
    public static String cells(List<CellSummary> summaries) {
        if (summaries.isEmpty()) {
            return "";
        }
        Schema schema = summaries.get(0).cell().schema();
        List<Integer> shown = new ArrayList<>();
        for (int c = 0; c < schema.columns().size(); c++) {
            int column = c;
            if (ALWAYS.contains(schema.columns().get(c).name())
                    || summaries.stream().map(s -> s.cell().csvFields().get(column)).distinct().count() > 1) {
                shown.add(c);
            }
        }
        List<String> metricNames = schema.metrics().stream().map(Metric::name).toList();
        List<List<String>> means = MEANS.stream().filter(m -> metricNames.contains(m.get(0))).toList();
        List<String> header = new ArrayList<>();
        shown.forEach(c -> header.add(schema.columns().get(c).name()));
        header.addAll(List.of("episodes", "error %", "± std"));
        means.forEach(m -> header.add(m.get(1)));
        TextTable table = new TextTable(header);
        for (CellSummary s : summaries) {
            List<String> row = new ArrayList<>();
            List<String> fields = s.cell().csvFields();
            shown.forEach(c -> row.add(fields.get(c)));
            MeanStd error = s.metric("mean_error");
            row.addAll(List.of(Integer.toString(s.episodes()), percent(error.mean()), percent(error.std())));
            means.forEach(m -> row.add(fixed(s.metric(m.get(0)).mean(), Integer.parseInt(m.get(2)))));
            table.add(row);
        }
        return table.render();
    }

    private static String count(double value) {
        return Long.toString((long) value);
    }

    private static String percent(double fraction) {
        return fixed(100 * fraction, 3);
    }

    private static String fixed(double value, int decimals) {
        return String.format(Locale.ROOT, "%." + decimals + "f", value);
    }
}
