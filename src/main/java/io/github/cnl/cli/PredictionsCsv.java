package io.github.cnl.cli;

import io.github.cnl.tasks.table.CsvText;
import java.util.ArrayList;
import java.util.List;

/**
 * The CSV that {@code cnl predict} writes for a table model: the columns kept from the query
 * ({@code --keep}, their text as it was, quoted where it must be), then the input columns, then one
 * column per output, named as the outputs, then the answer's columns ({@link #ANSWER_COLUMNS}:
 * the answering contexts' confidence, and 1 or 0 for whether the query lies inside a context and
 * inside the ranges learnt); numbers as {@link Double#toString(double)} gives them, so
 * they read back to the same bits; the query's delimiter; lines end with {@code \n}.
 */
final class PredictionsCsv {

    /** The columns that describe each answer, after the outputs. */
    static final List<String> ANSWER_COLUMNS = List.of("confidence", "inside_context", "inside_ranges");
    /** The prefix of an answer column whose name is taken by a column of the model or of {@code --keep}. */
    static final String PREFIX = "cnl_";

    private final char delimiter;
    private final List<String> header = new ArrayList<>();
    private final StringBuilder text = new StringBuilder();

    /**
     * @param delimiter the character between cells
     * @param kept the names of the columns kept from the query
     * @param inputs the input column names
     * @param outputs the output column names
     */
    PredictionsCsv(char delimiter, List<String> kept, List<String> inputs, List<String> outputs) {
        this.delimiter = delimiter;
        header.addAll(kept);
        header.addAll(inputs);
        header.addAll(outputs);
        List<String> taken = List.copyOf(header);
        for (String name : ANSWER_COLUMNS) {
            header.add(taken.contains(name) ? PREFIX + name : name);
        }
        List<String> quoted = new ArrayList<>();
        for (String name : header) {
            quoted.add(CsvText.quote(name, delimiter));
        }
        text.append(String.join(String.valueOf(delimiter), quoted)).append('\n');
    }

    /**
     * Adds one row.
     *
     * @param kept the kept cells' text
     * @param inputs the inputs
     * @param outputs the predicted outputs
     * @param confidence the answering contexts' confidence
     * @param insideContext whether the query lies inside a context
     * @param insideRanges whether the query lies inside the ranges learnt
     */
    void add(List<String> kept, double[] inputs, double[] outputs, double confidence, boolean insideContext,
            boolean insideRanges) {
        boolean first = true;
        for (String cell : kept) {
            first = separate(first);
            text.append(CsvText.quote(cell, delimiter));
        }
        for (double v : inputs) {
            first = separate(first);
            text.append(v);
        }
        for (double v : outputs) {
            first = separate(first);
            text.append(v);
        }
        text.append(delimiter).append(confidence).append(delimiter).append(insideContext ? 1 : 0).append(delimiter)
                .append(insideRanges ? 1 : 0).append('\n');
    }

    private boolean separate(boolean first) {
        if (!first) {
            text.append(delimiter);
        }
        return false;
    }

    /** @return the whole text */
    String text() {
        return text.toString();
    }
}
