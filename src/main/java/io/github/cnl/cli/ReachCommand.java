package io.github.cnl.cli;

import io.github.cnl.experiment.DirectoryLock;
import io.github.cnl.experiment.FileErrors;
import io.github.cnl.experiment.OutputPaths;
import io.github.cnl.persist.AtomicFile;
import io.github.cnl.persist.InvalidLearnerFileException;
import io.github.cnl.reach.ClosedLoop;
import io.github.cnl.reach.ReachResult;
import io.github.cnl.reach.ReacherFile;
import io.github.cnl.reach.ReacherModel;
import io.github.cnl.tasks.SampleSummary;
import io.github.cnl.tasks.arm.KinematicDampedLeastSquares;
import io.github.cnl.tasks.chain.ChainTask;
import io.github.cnl.tasks.chain.SolveRates;
import io.github.cnl.tasks.table.CsvTables;
import io.github.cnl.tasks.table.DataTable;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code cnl reach --model F --goals G.csv --attempts A --out R.csv [--save-model F2]}: the closed
 * loop of a saved reacher ({@code cnl run --exploitation jacobian --save-model}, {@link ReacherFile})
 * against its own task in simulation (the task's forward kinematics executes each posture), every
 * execution learnt, goal after goal in the file's order. {@code R.csv} has per goal the goal
 * ({@code goal_x,goal_y[,goal_z]}), the best executed posture (one column per joint: the chain's joint
 * names, {@code theta1..thetaN} for an arm), where it landed ({@code x,y[,z]}), the distance from the
 * goal to the landing in the task's unit (metres for a chain: {@code error}) and the executions used
 * ({@code attempts}); numbers as {@link Double#toString(double)} writes them. A one-line summary
 * follows: for a chain the shares of goals within 1 mm and 5 mm ({@link SolveRates}) and the median
 * error, for an arm the median error, also in percent of the reachable diameter. With
 * {@code --save-model F2} the reacher that learnt every execution is saved to F2.
 *
 * <p>Everything is checked before any work, one line and exit code 2: the model (missing, refused,
 * not a reacher, that learnt nothing), the goals (a header of the task's coordinates, at least one
 * goal, every cell a number: a bad cell is named by its line and column), {@code --attempts} in
 * [1, {@value #MAX_ATTEMPTS}], and the outputs ({@link OutputPaths}: no link, no input, a locked file;
 * {@code --out -} writes the table to standard output and the summary to standard error).
 */
@Command(name = "reach", mixinStandardHelpOptions = true, sortOptions = false,
        header = "Reach goals with a saved reacher's closed loop, in simulation, learning every execution.",
        description = "Runs the closed loop of a reacher saved by 'cnl run --exploitation jacobian --save-model'"
                + " against its own task's forward kinematics: per goal, at most --attempts executions, each"
                + " learnt; writes the posture, the landing, the error (the task's unit, metres for a robot) and"
                + " the executions used.")
final class ReachCommand implements Callable<Integer> {

    /** The most executions per goal. */
    static final int MAX_ATTEMPTS = 1000;

    private static final String STANDARD_OUTPUT = "-";

    @Spec
    private CommandSpec spec;

    @Option(names = "--model", required = true, paramLabel = "FILE",
            description = "a reacher saved by 'cnl run --exploitation jacobian --save-model' or 'cnl reach --save-model'")
    private Path model;

    @Option(names = "--goals", required = true, paramLabel = "G.csv",
            description = "the goals: a CSV table with a header and the columns x,y (x,y,z for a spatial arm or a robot)")
    private Path goals;

    @Option(names = "--attempts", required = true, paramLabel = "A",
            description = "executions per goal at most, in [1, " + MAX_ATTEMPTS + "]")
    private int attempts;

    @Option(names = "--out", required = true, paramLabel = "R.csv",
            description = "where to write one row per goal ('-': standard output)")
    private Path out;

    @Option(names = "--save-model", paramLabel = "F2",
            description = "where to save the reacher once it has learnt every execution (not the --model file)")
    private Path saveModel;

    /** For picocli. */
    ReachCommand() {
    }

    /**
     * @return 0 once every goal is reached and written, 2 if an input is refused (one line on the error
     *     stream, nothing written)
     * @throws IOException if an output cannot be written after the checks
     */
    @Override
    public Integer call() throws IOException {
        if (attempts < 1 || attempts > MAX_ATTEMPTS) {
            return UserFiles.refuse(spec, "--attempts must be in [1, " + MAX_ATTEMPTS + "], got " + attempts);
        }
        ReacherModel reacher;
        try {
            reacher = ReacherFile.read(model);
        } catch (InvalidLearnerFileException e) {
            return UserFiles.refuse(spec, e.getMessage());
        } catch (IOException e) {
            return UserFiles.refuse(spec, FileErrors.unreadable("model file", model, e));
        }
        if (reacher.reacher().situations() == 0) {
            return UserFiles.refuse(spec, model + " holds a reacher that has learnt nothing yet");
        }
        List<double[]> targets;
        try {
            targets = goals(reacher.coordinateNames());
        } catch (IllegalArgumentException e) {
            return UserFiles.refuse(spec, e.getMessage());
        } catch (IOException e) {
            return UserFiles.refuse(spec, FileErrors.unreadable("--goals", goals, e));
        }
        boolean standardOutput = STANDARD_OUTPUT.equals(out.toString());
        Map<String, Path> inputs = new HashMap<>();
        inputs.put("--model", model);
        inputs.put("--goals", goals);
        DirectoryLock writing = null;
        DirectoryLock saving = null;
        try {
            if (!standardOutput) {
                writing = OutputPaths.claimFile("--out", out, inputs);
            }
            if (saveModel != null) {
                Map<String, Path> others = new HashMap<>(inputs);
                others.put("--out", standardOutput ? null : out);
                saving = OutputPaths.claimFile("--save-model", saveModel, others);
            }
        } catch (IllegalArgumentException e) {
            close(writing);
            return UserFiles.refuse(spec, e.getMessage());
        }
        try (DirectoryLock w = writing; DirectoryLock s = saving) {
            return reach(reacher, targets, standardOutput);
        }
    }

    private int reach(ReacherModel reacher, List<double[]> targets, boolean standardOutput) throws IOException {
        ClosedLoop loop = reacher.closedLoop(reacher.reacher().reachSettings().toBuilder().attempts(attempts).build());
        int d = reacher.reacher().taskDimension();
        List<String> columns = new ArrayList<>();
        for (String c : reacher.coordinateNames()) {
            columns.add("goal_" + c);
        }
        columns.addAll(reacher.jointNames());
        columns.addAll(reacher.coordinateNames());
        columns.add("error");
        columns.add("attempts");
        StringBuilder text = new StringBuilder(String.join(",", columns)).append('\n');
        double[] errors = new double[targets.size()];
        for (int g = 0; g < errors.length; g++) {
            double[] goal = targets.get(g);
            ReachResult r = loop.reach(goal);
            double[] landing = r.position();
            errors[g] = KinematicDampedLeastSquares.distance(goal, landing);
            List<String> cells = new ArrayList<>();
            for (double v : goal) {
                cells.add(Double.toString(v));
            }
            for (double v : r.posture()) {
                cells.add(Double.toString(v));
            }
            for (double v : landing) {
                cells.add(Double.toString(v));
            }
            cells.add(Double.toString(errors[g]));
            cells.add(Integer.toString(r.executions()));
            text.append(String.join(",", cells)).append('\n');
        }
        String summary = summary(reacher, errors, d);
        if (standardOutput) {
            PrintWriter printer = spec.commandLine().getOut();
            printer.print(text);
            printer.flush();
        } else {
            AtomicFile.writeString(out, text.toString());
        }
        if (saveModel != null) {
            ReacherFile.write(saveModel, reacher);
        }
        if (standardOutput) {
            Cli.warn(spec, summary);
        } else {
            PrintWriter printer = spec.commandLine().getOut();
            printer.println(summary);
            printer.println(Cli.label(out) + out);
            if (saveModel != null) {
                printer.println(Cli.label(saveModel) + saveModel);
            }
            printer.flush();
        }
        return 0;
    }

    private String summary(ReacherModel reacher, double[] errors, int d) {
        String head = "reached " + errors.length + " goals of " + goals + " in at most " + attempts + " executions each: ";
        if (reacher.task() instanceof ChainTask) {
            SolveRates rates = SolveRates.of(errors);
            return head + String.format(Locale.ROOT, "%.1f %% within 1 mm, %.1f %% within 5 mm, median error %.6f m",
                    100 * rates.solved1mm(), 100 * rates.solved5mm(), rates.medianErrorM());
        }
        double median = SampleSummary.of(errors).median();
        return head + String.format(Locale.ROOT, "median error %s (%.4f %% of the reachable diameter)",
                PredictCommand.number(median, 6), 100 * median / reacher.reachable().diameter());
    }

    /** The goals of the file: its columns must be the task's coordinates, in order, with at least one row. */
    private List<double[]> goals(List<String> coordinates) throws IOException {
        DataTable table = CsvTables.read(goals);
        if (!table.columns().equals(coordinates)) {
            throw new IllegalArgumentException("--goals " + goals + " must have the columns " + String.join(",",
                    coordinates) + " (a goal of the model's task, " + coordinates.size() + " coordinates), got "
                    + String.join(",", table.columns()));
        }
        if (table.rowCount() == 0) {
            throw new IllegalArgumentException("--goals " + goals + " holds no goal");
        }
        return table.rows();
    }

    private static void close(DirectoryLock lock) throws IOException {
        if (lock != null) {
            lock.close();
        }
    }
}
