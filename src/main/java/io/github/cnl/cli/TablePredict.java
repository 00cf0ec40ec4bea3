package io.github.cnl.cli;

import io.github.cnl.core.AnswerMode;
import io.github.cnl.core.Exploitation;
import io.github.cnl.experiment.DirectoryLock;
import io.github.cnl.experiment.OutputPaths;
import io.github.cnl.persist.AtomicFile;
import io.github.cnl.persist.InvalidLearnerFileException;
import io.github.cnl.persist.LearnerFile;
import io.github.cnl.tasks.DescriptionReader;
import io.github.cnl.tasks.table.CsvText;
import io.github.cnl.tasks.table.DataTable;
import io.github.cnl.tasks.table.TableColumns;
import io.github.cnl.tasks.table.TableModel;
import io.github.cnl.tasks.table.TableModelFile;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.ParameterException;

/**
 * {@code cnl predict} for a table model: reads the query's input columns by name (other columns
 * are not read and may hold text), and writes {@link PredictionsCsv} to {@code --out}, a file
 * written atomically or {@code -} for standard output (the summary line then goes to standard
 * error), answered as {@code --answer} says or as the model's default, and counts the rows that
 * extrapolate on standard error. Everything is checked before the predictions are made.
 */
final class TablePredict {

    /** The {@code --out} value that writes to standard output. */
    static final String STANDARD_OUTPUT = "-";

    private final CommandSpec spec;
    private final CsvOptions csv;

    /**
     * @param spec the predict command
     * @param csv its CSV options
     */
    TablePredict(CommandSpec spec, CsvOptions csv) {
        this.spec = spec;
        this.csv = csv;
    }

    /**
     * @param model the model file, for messages
     * @param contents what it holds, a table task
     * @param data the query file, null if not given
     * @param out the output, null if not given
     * @param keep the query's columns to carry into the predictions
     * @param goals the goals given (refused for a table)
     * @param answer how to answer, null for the model's own default
     * @return the exit code
     * @throws IOException if the predictions cannot be written after the checks
     */
    int run(Path model, LearnerFile.Contents contents, Path data, Path out, List<String> keep, List<String> goals,
            AnswerMode answer) throws IOException {
        TableModel tableModel;
        try {
            tableModel = TableModelFile.of(model, contents);
        } catch (InvalidLearnerFileException e) {
            return UserFiles.refuse(spec, e.getMessage());
        }
        TableColumns columns = tableModel.columns();
        String what = model + " is a model of a table (inputs " + String.join(",", columns.inputs())
                + ", outputs " + String.join(",", columns.outputs()) + ")";
        if (!goals.isEmpty()) {
            return UserFiles.refuse(spec, what + ": give --data QUERY.csv --out PREDICTIONS.csv, not --goal");
        }
        if (data == null || out == null) {
            throw new ParameterException(spec.commandLine(), what + ": give --data QUERY.csv and --out PREDICTIONS.csv");
        }
        if (tableModel.learner().snapshot().size() == 0) {
            return UserFiles.refuse(spec, model + " holds a learner that has learnt nothing yet");
        }
        CsvText query;
        DataTable inputs;
        int[] kept;
        try {
            query = csv.read(spec, "--data", data);
            inputs = columns.numbersOf(query, false);
            kept = keptColumns(query, columns, keep);
        } catch (CsvOptions.Refused | IllegalArgumentException e) {
            return UserFiles.refuse(spec, e.getMessage());
        }
        boolean standardOutput = STANDARD_OUTPUT.equals(out.toString());
        DirectoryLock writing = null;
        if (!standardOutput) {
            try {
                writing = OutputPaths.claimFile("--out", out, Map.of("--model", model, "--data", data));
            } catch (IllegalArgumentException e) {
                return UserFiles.refuse(spec, e.getMessage());
            }
        }
        try (DirectoryLock lock = writing) {
            return predict(tableModel, query, inputs, kept, answer, data, out, standardOutput);
        }
    }

    private int predict(TableModel tableModel, CsvText query, DataTable inputs, int[] kept, AnswerMode answer,
            Path data, Path out, boolean standardOutput) throws IOException {
        TableColumns columns = tableModel.columns();
        PredictionsCsv predictions = new PredictionsCsv(query.delimiter(), names(query, kept), columns.inputs(),
                columns.outputs());
        AnswerMode mode = answer == null ? tableModel.learner().config().answer() : answer;
        double[][] rows = inputs.rows().toArray(new double[0][]);
        List<Exploitation> answers = tableModel.learner().exploitAll(rows, mode);
        int outsideContext = 0;
        int outsideRanges = 0;
        int extrapolated = 0;
        for (int i = 0; i < rows.length; i++) {
            List<String> cells = new ArrayList<>(kept.length);
            for (int j : kept) {
                cells.add(query.cell(i, j));
            }
            Exploitation a = answers.get(i);
            predictions.add(cells, rows[i], a.predictions(), a.confidence(), a.insideContext(), a.insideRanges());
            outsideContext += a.insideContext() ? 0 : 1;
            outsideRanges += a.insideRanges() ? 0 : 1;
            extrapolated += a.extrapolated() ? 1 : 0;
        }
        String summary = "predicted " + inputs.rowCount() + " rows of " + data + " (" + columns.outputs().size()
                + " outputs: " + String.join(", ", columns.outputs()) + ", answer " + DescriptionReader.name(mode)
                + "): " + out;
        if (extrapolated > 0) {
            Cli.warn(spec, extrapolated + " of " + rows.length + " rows extrapolate (outside every context: "
                    + outsideContext + ", outside the ranges learnt: " + outsideRanges + ")");
        }
        if (standardOutput) {
            PrintWriter printer = spec.commandLine().getOut();
            printer.print(predictions.text());
            printer.flush();
            Cli.warn(spec, summary);
        } else {
            AtomicFile.writeString(out, predictions.text());
            PrintWriter printer = spec.commandLine().getOut();
            printer.println(summary);
            printer.flush();
        }
        return 0;
    }

    private static int[] keptColumns(CsvText query, TableColumns columns, List<String> keep) {
        int[] idx = new int[keep.size()];
        for (int k = 0; k < idx.length; k++) {
            String name = keep.get(k).strip();
            if (columns.inputs().contains(name) || columns.outputs().contains(name)) {
                throw new IllegalArgumentException("--keep " + name + ": \"" + name + "\" is an "
                        + (columns.inputs().contains(name) ? "input, which the predictions repeat anyway"
                                : "output, whose predicted values the predictions hold")
                        + "; keep other columns");
            }
            idx[k] = query.columnIndex(name);
            if (idx[k] < 0) {
                throw new IllegalArgumentException("--keep " + name + ": " + query.source() + " has no column \"" + name
                        + "\"; its columns are " + String.join(", ", query.columns()));
            }
            for (int j = 0; j < k; j++) {
                if (idx[j] == idx[k]) {
                    throw new IllegalArgumentException("--keep names \"" + name + "\" twice");
                }
            }
        }
        return idx;
    }

    private static List<String> names(CsvText query, int[] kept) {
        List<String> names = new ArrayList<>(kept.length);
        for (int j : kept) {
            names.add(query.columns().get(j));
        }
        return names;
    }
}
