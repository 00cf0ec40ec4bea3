package io.github.cnl.cli;

import io.github.cnl.core.AnswerMode;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.experiment.DirectoryLock;
import io.github.cnl.experiment.OutputPaths;
import io.github.cnl.tasks.TaskLearner;
import io.github.cnl.tasks.table.CsvText;
import io.github.cnl.tasks.table.DataTable;
import io.github.cnl.tasks.table.RowOrder;
import io.github.cnl.tasks.table.ScoreReport;
import io.github.cnl.tasks.table.TableColumns;
import io.github.cnl.tasks.table.TableModel;
import io.github.cnl.tasks.table.TableModelFile;
import io.github.cnl.tasks.table.TableScore;
import io.github.cnl.tasks.table.TableSettings;
import io.github.cnl.tasks.table.TableTask;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code cnl learn --data FILE.csv --inputs a,b --outputs c,d --save-model MODEL.json}: learns a
 * user's table of numbers with one learner of m outputs and saves it as one model file (the learner
 * and the table task's description, with the column names), for {@code cnl predict --model}.
 *
 * <p>Everything is checked before any learning: the options, the CSV (an empty file, a header
 * without a named column, a cell that is not a number each give one line and exit code 2) and the
 * model file's directory. The rows are learnt {@code --passes} times, each pass in a new seeded
 * shuffled order ({@link RowOrder#SHUFFLED}) unless {@code --file-order}. The learner's
 * configuration is {@link TableSettings#config}'s, the scales taken from the file's column ranges,
 * with {@link TableSettings#defaults()} for the options not given. It prints one line: rows,
 * contexts, and each output's training mean absolute error beside that of predicting the output's
 * mean; {@code --test-fraction} adds the score table on the rows held out, {@code --model}
 * continues a saved model, {@code --keep-rows} keeps the rows learnt in the model file
 * (docs/SPECIFICATION.md §16).
 */
@Command(name = "learn", mixinStandardHelpOptions = true, sortOptions = false,
        header = "Learn a CSV table of numbers and save the model in one file.",
        description = "Learns the --outputs columns of a CSV file from its --inputs columns with one learner "
                + "of several outputs, and saves it into one model file for 'cnl predict --model FILE --data'.")
final class LearnCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--data", required = true, paramLabel = "FILE.csv",
            description = "The table: a header of column names, then rows of numbers.")
    Path data;

    @Option(names = "--inputs", paramLabel = "a,b,...",
            description = "The input columns, in order (required unless --model).")
    String inputs;

    @Option(names = "--outputs", paramLabel = "c,d,...",
            description = "The output columns, in order (required unless --model).")
    String outputs;

    @Option(names = "--save-model", required = true, paramLabel = "MODEL.json",
            description = "The model file to write (replaced atomically if it exists).")
    Path saveModel;

    @Option(names = "--model", paramLabel = "MODEL.json",
            description = "Continue training this saved model on the rows of --data (its columns and learner"
                    + " options are kept); the result goes to --save-model.")
    Path model;

    @Option(names = "--precision", paramLabel = "RHO",
            description = "Precision range rho in (0, 1], a fraction of each input's range in the file"
                    + " (default: ${DEFAULT-VALUE}).")
    double precision = TableSettings.DEFAULT_PRECISION_RANGE;

    @Option(names = {"--neighborhood", "--neighbourhood"}, paramLabel = "KN",
            description = "Neighbourhood multiplier k_N >= 0; 0 turns cooperation off (default: ${DEFAULT-VALUE}).")
    double neighborhood = TableSettings.DEFAULT_NEIGHBORHOOD_MULTIPLIER;

    @Option(names = "--margin-fraction", paramLabel = "F",
            description = "Error margin of each output as a fraction in (0, 1] of its span in the file"
                    + " (default: ${DEFAULT-VALUE}).")
    double marginFraction = TableSettings.DEFAULT_MARGIN_FRACTION;

    @Option(names = "--error-margin", paramLabel = "E[,E...]", split = ",",
            description = "Error margin in the outputs' units, instead of --margin-fraction: one for all outputs"
                    + " or one per output.")
    List<Double> errorMargins = new ArrayList<>();

    @Option(names = "--answer", paramLabel = "paper|pooled",
            description = "How the model answers by default: the best context (paper) or the nearest contexts"
                    + " pooled in one local affine fit (pooled) (default: ${DEFAULT-VALUE}).")
    AnswerMode answer = TableSettings.DEFAULT_ANSWER;

    @Option(names = "--endogenous-weight", paramLabel = "W",
            description = "Weight of the endogenous situations in [" + LearnerConfig.MIN_WEIGHT + ", 1)"
                    + " (default: ${DEFAULT-VALUE}).")
    double endogenousWeight = LearnerConfig.DEFAULT_ENDOGENOUS_WEIGHT;

    @Option(names = "--passes", paramLabel = "P", description = "Passes over the rows, in [1, "
            + TableSettings.MAX_PASSES + "] (default: ${DEFAULT-VALUE}).")
    int passes = TableSettings.DEFAULT_PASSES;

    @Option(names = "--file-order", description = "Learn the rows in the file's order, not shuffled.")
    boolean fileOrder;

    @Option(names = "--seed", paramLabel = "SEED", description = "Seed of the learner, the row order and the rows"
            + " held out (default: ${DEFAULT-VALUE}).")
    long seed;

    @Option(names = "--test-fraction", paramLabel = "F",
            description = "Hold this fraction of the rows out, in (0, 1), seeded: learn the others and print the"
                    + " scores on the rows held out.")
    Double testFraction;

    @Option(names = "--keep-rows", description = "Keep the rows learnt in the model file, so that 'cnl score' sets"
            + " the model beside the training mean and the nearest training row.")
    boolean keepRows;

    @Option(names = "--tune", description = "Choose the precision, margin fraction, neighbourhood, passes and"
            + " answer by their error on a seeded fifth of the rows held out, print each setting tried, and learn the"
            + " best on all rows.")
    boolean tune;

    @Option(names = "--tune-seconds", paramLabel = "S",
            description = "The time budget of --tune, >= 0 (0: the whole grid) (default: ${DEFAULT-VALUE}).")
    double tuneSeconds = 60;

    @Option(names = "--threads", paramLabel = "N",
            description = "Trainings of --tune run at once (default: the available processors, ${DEFAULT-VALUE}).")
    int threads = Runtime.getRuntime().availableProcessors();

    @Option(names = "--quiet", description = "No progress on standard error.")
    boolean quiet;

    @Mixin
    CsvOptions csv = new CsvOptions();

    /** For picocli. */
    public LearnCommand() {
    }

    /**
     * @return 0 once the model is saved, 2 for a bad option or file (one line, nothing written)
     * @throws IOException if the model cannot be written after learning
     */
    @Override
    public Integer call() throws IOException {
        if (passes < 1 || passes > TableSettings.MAX_PASSES) {
            throw Cli.usage(spec, "--passes must be in [1, " + TableSettings.MAX_PASSES + "], got " + passes);
        }
        if (testFraction != null && !(testFraction > 0 && testFraction < 1)) {
            throw Cli.usage(spec, "--test-fraction must be in (0, 1), got " + testFraction);
        }
        Optional<TableModel> start;
        TableColumns columns;
        DataTable table;
        try {
            start = model == null ? Optional.empty() : Optional.of(TableModels.read(spec, "--model", model));
            columns = start.isPresent() ? startColumns(start.get()) : newColumns();
            CsvText text = csv.read(spec, "--data", data);
            table = columns.numbersOf(text, true);
        } catch (CsvOptions.Refused | IllegalArgumentException e) {
            return UserFiles.refuse(spec, e.getMessage());
        }
        DataTable heldOut = null;
        if (testFraction != null) {
            int count = HeldOutRows.count(table.rowCount(), testFraction);
            if (count < 1 || count >= table.rowCount()) {
                throw Cli.usage(spec, "--test-fraction " + testFraction + " of " + table.rowCount() + " rows holds out "
                        + count + " rows; it must hold out at least one and keep at least one");
            }
            HeldOutRows.Split split = HeldOutRows.split(table, count, seed, HeldOutRows.TEST_STREAM);
            table = split.kept();
            heldOut = split.heldOut();
        }
        TableTask task = TableTask.of(columns, table).withOrder(fileOrder ? RowOrder.FILE : RowOrder.SHUFFLED);
        Optional<DataTable> rows = keptRows(start, table);
        if (tune) {
            checkTuning(table.rowCount());
        }
        LearnerConfig config = start.isPresent() || tune ? null : config(task);
        if (start.isEmpty()) {
            for (String warning : TableSettings.warnings(task)) {
                Cli.warn(spec, warning);
            }
        }
        long cycles = (long) table.rowCount() * (tune ? TableTuning.PASSES.get(TableTuning.PASSES.size() - 1) : passes);
        if (cycles > Integer.MAX_VALUE) {
            throw Cli.usage(spec, "--passes " + passes + " over " + table.rowCount() + " rows makes more than "
                    + Integer.MAX_VALUE + " learning cycles");
        }
        DirectoryLock saving;
        try {
            saving = OutputPaths.claimFile("--save-model", saveModel, inputs());
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, e);
        }
        TableModel learnt;
        TaskLearner learner;
        try (saving) {
            int passesLearnt = passes;
            if (tune) {
                TableSettings best = tuned(task);
                config = best.config(task, seed).toBuilder().endogenousWeight(endogenousWeight).build();
                passesLearnt = best.passes();
            }
            learner = start.isPresent() ? TaskLearner.of(start.get().learner())
                    : TableTraining.newLearner(config, task.outputs(), seed);
            TableTraining.learn(learner, task, passesLearnt, seed, progress());
            learnt = new TableModel(learner.learner(), task, rows);
            TableModelFile.write(saveModel, learnt);
        }
        TableScore score = task.evaluate(learner::predict);
        PrintWriter out = spec.commandLine().getOut();
        out.println(summary(task, learner, score, heldOut, rows.isPresent()));
        if (heldOut != null) {
            out.print(ScoreText.table(ScoreReport.of(columns, heldOut, learnt::predict, Optional.of(table))));
        }
        out.flush();
        return 0;
    }

    /** With --tune: no --model, and none of the options it chooses. */
    private void checkTuning(int rowCount) {
        if (model != null) {
            throw Cli.usage(spec, "--tune learns a new model; it cannot continue --model " + model);
        }
        for (String option : TUNED_OPTIONS) {
            if (spec.commandLine().getParseResult().hasMatchedOption(option)) {
                throw Cli.usage(spec, option + " cannot be given with --tune, which chooses it");
            }
        }
        if (tuneSeconds < 0) {
            throw Cli.usage(spec, "--tune-seconds must be >= 0 (0: no limit), got " + tuneSeconds);
        }
        Cli.checkThreads(spec, threads);
        if (rowCount < TUNE_MIN_ROWS) {
            throw Cli.usage(spec, "--tune needs at least " + TUNE_MIN_ROWS + " rows to learn, got " + rowCount);
        }
    }

    private static final List<String> TUNED_OPTIONS = List.of("--precision", "--neighborhood", "--margin-fraction",
            "--error-margin", "--passes", "--answer");

    /** The fewest rows that --tune tunes on: a fifth held out must leave rows to learn. */
    static final int TUNE_MIN_ROWS = 5;

    /** Tunes on the task's rows, prints each setting tried and the best, and returns the best. */
    private TableSettings tuned(TableTask task) {
        PrintWriter out = spec.commandLine().getOut();
        TableTuning.Result result = TableTuning.tune(task, seed, endogenousWeight, threads,
                (long) (tuneSeconds * 1e9), System::nanoTime, out);
        TableSettings best = result.best();
        out.println(String.format(Locale.ROOT, "tune: best precision %s, margin-fraction %s, neighborhood %s,"
                + " passes %d, answer %s, of %d settings (%d of %d trainings%s); learnt again on all %d rows",
                best.precisionRange(), best.marginFraction(), best.neighborhoodMultiplier(), best.passes(),
                best.answer().name().toLowerCase(Locale.ROOT), result.trials().size(), result.trainings(),
                result.planned(), result.trainings() < result.planned() ? ", the others beyond --tune-seconds" : "",
                task.training().orElseThrow().rowCount()));
        out.flush();
        return best;
    }

    /** The files read, that the model must not be written over. */
    private Map<String, Path> inputs() {
        Map<String, Path> in = new LinkedHashMap<>();
        in.put("--data", data);
        if (model != null) {
            in.put("--model", model);
        }
        return in;
    }

    private LearningProgress progress() {
        return new LearningProgress(spec.commandLine().getErr(), quiet, System::nanoTime, spec.qualifiedName());
    }

    private TableColumns newColumns() {
        if (inputs == null || outputs == null) {
            throw Cli.usage(spec, "give --inputs and --outputs (the columns to learn), or --model to continue a saved"
                    + " model");
        }
        return TableColumns.parse(inputs, outputs);
    }

    /** The columns of a model continued; the learner options are its own. */
    private TableColumns startColumns(TableModel start) {
        TableColumns own = start.columns();
        if (inputs != null && !names(inputs).equals(own.inputs())
                || outputs != null && !names(outputs).equals(own.outputs())) {
            throw new IllegalArgumentException("--model " + model + " learnt inputs " + String.join(",", own.inputs())
                    + " and outputs " + String.join(",", own.outputs()) + "; give these columns or leave --inputs and"
                    + " --outputs out");
        }
        for (String option : LEARNER_OPTIONS) {
            if (spec.commandLine().getParseResult().hasMatchedOption(option)) {
                throw new IllegalArgumentException(option + " cannot change the learner of --model " + model
                        + ", which keeps its own options; leave it out, or learn a new model without --model");
            }
        }
        if (keepRows && start.trainingRows().isEmpty()) {
            throw new IllegalArgumentException("--keep-rows: --model " + model + " holds no training rows, so the"
                    + " new model could not hold all the rows it learnt; learn it again with --keep-rows");
        }
        return own;
    }

    private static final List<String> LEARNER_OPTIONS = List.of("--precision", "--neighborhood", "--error-margin",
            "--margin-fraction", "--endogenous-weight", "--answer");

    private static List<String> names(String list) {
        return java.util.Arrays.stream(list.split(",", -1)).map(String::strip).toList();
    }

    /**
     * The rows the saved model keeps: a continued model's and these, or these if asked.
     *
     * @param learnt the rows learnt, of the input then the output columns
     */
    private Optional<DataTable> keptRows(Optional<TableModel> start, DataTable learnt) {
        Optional<DataTable> before = start.flatMap(TableModel::trainingRows);
        if (before.isPresent()) {
            List<double[]> all = before.get().rows();
            all.addAll(learnt.rows());
            return Optional.of(DataTable.of(learnt.source(), learnt.columns(), all));
        }
        return keepRows ? Optional.of(learnt) : Optional.empty();
    }

    /** The table's settings with the options given ({@link TableSettings#config}), and absolute margins if given. */
    private LearnerConfig config(TableTask task) {
        int m = task.outputs();
        if (!errorMargins.isEmpty() && errorMargins.size() != 1 && errorMargins.size() != m) {
            throw Cli.usage(spec, "--error-margin takes one value for all outputs or one per output (" + m
                    + "), got " + errorMargins.size());
        }
        if (!errorMargins.isEmpty() && spec.commandLine().getParseResult().hasMatchedOption("--margin-fraction")) {
            throw Cli.usage(spec, "give --error-margin or --margin-fraction, not both");
        }
        try {
            LearnerConfig config = settings().config(task, seed).toBuilder().endogenousWeight(endogenousWeight).build();
            if (errorMargins.isEmpty()) {
                return config;
            }
            double[] margins = new double[m];
            for (int k = 0; k < m; k++) {
                margins[k] = errorMargins.get(errorMargins.size() == 1 ? 0 : k);
            }
            return config.toBuilder().errorMargins(margins).build();
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, option(e.getMessage()));
        }
    }

    /** The settings of the options given. */
    private TableSettings settings() {
        try {
            return new TableSettings(precision, neighborhood, marginFraction, passes, answer);
        } catch (IllegalArgumentException e) {
            throw Cli.usage(spec, option(e.getMessage()));
        }
    }

    /** The learner's message in the command's words: {@code precisionRange} is {@code --precision}. */
    private static String option(String message) {
        return message.replaceFirst("^precisionRange", "--precision")
                .replaceFirst("^marginFraction", "--margin-fraction")
                .replaceFirst("^neighborhoodMultiplier", "--neighborhood")
                .replaceFirst("^endogenousWeight", "--endogenous-weight")
                .replaceFirst("^errorMargins?(\\[\\d+])?", "--error-margin$1");
    }

    private String summary(TableTask task, TaskLearner learner, TableScore score, DataTable heldOut, boolean rows) {
        StringBuilder b = new StringBuilder();
        String what = heldOut == null ? score.rows() + " rows of " + data
                : score.rows() + " rows of " + data + " (" + heldOut.rowCount() + " more held out)";
        b.append(String.format(Locale.ROOT, "learnt %s (%d inputs, %d outputs, %d cycles): %d contexts;"
                + " training MAE", what, task.perceptions(), task.outputs(),
                learner.statistics().learningCycles(), learner.statistics().contextsAlive()));
        double[] mae = score.meanAbsoluteError();
        double[] base = score.baselineMeanAbsoluteError();
        for (int k = 0; k < mae.length; k++) {
            b.append(k == 0 ? " " : ", ").append(String.format(Locale.ROOT, "%s %.6g (mean: %.6g)",
                    score.outputs().get(k), mae[k], base[k]));
        }
        b.append("; saved ").append(saveModel);
        if (model != null) {
            b.append(" (continued from ").append(model).append(')');
        }
        if (rows) {
            b.append(", with its training rows");
        }
        if (heldOut != null) {
            b.append("; scores on the ").append(heldOut.rowCount()).append(" rows held out:");
        }
        return b.toString();
    }
}
