package io.github.cnl.experiment;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Function;

/**
 * The tables the command line prints: goal errors in percent of the reachable zone's diameter
 * (the CSV files keep fractions), counts as means.
 */
public final class ResultTable {

    private ResultTable() {
    }

    /**
     * One line per experience of one cell, then their mean and sample standard deviation.
     *
     * @param rows the experiences, at least one, all of one cell
     * @return the table
     * @throws IllegalArgumentException if rows is empty or mixes cells
     */
    public static String episodes(List<EpisodeRow> rows) {
        if (rows.isEmpty()) {
            throw new IllegalArgumentException("rows must hold at least one row, got 0");
        }
        TextTable table = new TextTable(List.of("episode", "seed", "error %", "median %", "std %", "contexts",
                "endo kept", "neighbours", "learn s", "exploit s"));
        for (EpisodeRow r : rows) {
            table.add(List.of(Integer.toString(r.episode()), Long.toString(r.seed()), percent(r.meanError()),
                    percent(r.medianError()), percent(r.stdError()), Integer.toString(r.contexts()),
                    Long.toString(r.endogenousKept()), fixed(r.meanNeighborhood(), 2), fixed(r.learningSeconds(), 2),
                    fixed(r.exploitationSeconds(), 3)));
        }
        CellSummary s = CellSummary.of(rows.get(0).cell(), rows);
        table.add(statistics(s, "mean", MeanStd::mean));
        table.add(statistics(s, "std", MeanStd::std));
        return table.render();
    }

    private static List<String> statistics(CellSummary s, String label, Function<MeanStd, Double> which) {
        return List.of(label, "", percent(which.apply(s.metric(EpisodeMetric.MEAN_ERROR))),
                percent(which.apply(s.metric(EpisodeMetric.MEDIAN_ERROR))),
                percent(which.apply(s.metric(EpisodeMetric.STD_ERROR))),
                fixed(which.apply(s.metric(EpisodeMetric.CONTEXTS)), 1),
                fixed(which.apply(s.metric(EpisodeMetric.ENDOGENOUS_KEPT)), 1),
                fixed(which.apply(s.metric(EpisodeMetric.MEAN_NEIGHBORHOOD)), 2),
                fixed(which.apply(s.metric(EpisodeMetric.LEARNING_S)), 2),
                fixed(which.apply(s.metric(EpisodeMetric.EXPLOITATION_S)), 3));
    }

    /**
     * One line per cell: the joints, ρ and k_N columns, any other cell column whose value varies, the
     * number of episodes, the goal error's mean and standard deviation over them, and mean counts.
     *
     * @param summaries the cells
     * @return the table (just the header if there is no cell)
     */
    public static String cells(List<CellSummary> summaries) {
        List<Integer> shown = new ArrayList<>();
        for (int c = 0; c < GridCell.COLUMNS.size(); c++) {
            String name = GridCell.COLUMNS.get(c);
            boolean always = name.equals("joints") || name.equals("precision") || name.equals("neighborhood");
            int column = c;
            if (always || summaries.stream().map(s -> s.cell().csvFields().get(column)).distinct().count() > 1) {
                shown.add(c);
            }
        }
        List<String> header = new ArrayList<>();
        shown.forEach(c -> header.add(GridCell.COLUMNS.get(c)));
        header.addAll(List.of("episodes", "error %", "± std", "contexts", "endo kept", "neighbours", "learn s"));
        TextTable table = new TextTable(header);
        for (CellSummary s : summaries) {
            List<String> row = new ArrayList<>();
            List<String> fields = s.cell().csvFields();
            shown.forEach(c -> row.add(fields.get(c)));
            MeanStd error = s.metric(EpisodeMetric.MEAN_ERROR);
            row.addAll(List.of(Integer.toString(s.episodes()), percent(error.mean()), percent(error.std()),
                    fixed(s.metric(EpisodeMetric.CONTEXTS).mean(), 1),
                    fixed(s.metric(EpisodeMetric.ENDOGENOUS_KEPT).mean(), 1),
                    fixed(s.metric(EpisodeMetric.MEAN_NEIGHBORHOOD).mean(), 2),
                    fixed(s.metric(EpisodeMetric.LEARNING_S).mean(), 2)));
            table.add(row);
        }
        return table.render();
    }

    private static String percent(double fraction) {
        return fixed(100 * fraction, 3);
    }

    private static String fixed(double value, int decimals) {
        return String.format(Locale.ROOT, "%." + decimals + "f", value);
    }
}
