package io.github.cnl.cli;

import io.github.cnl.core.AnswerMode;
import io.github.cnl.core.ContextLearner;
import io.github.cnl.experiment.FileErrors;
import io.github.cnl.persist.InvalidLearnerFileException;
import io.github.cnl.persist.LearnerFile;
import io.github.cnl.reach.ReachableSet;
import io.github.cnl.reach.Reacher;
import io.github.cnl.reach.ReacherFile;
import io.github.cnl.reach.ReacherModel;
import io.github.cnl.tasks.Answer;
import io.github.cnl.tasks.TaskDescription;
import io.github.cnl.tasks.TaskLearner;
import io.github.cnl.tasks.arm.ArmModel;
import io.github.cnl.tasks.arm.ArmModelFile;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.catalog.TaskCatalog;
import io.github.cnl.tasks.chain.ChainTask;
import io.github.cnl.tasks.table.TableTask;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/**
 * {@code cnl predict --model FILE ...}: answers from a saved model, one file holding the learner and
 * its task's description. For an arm model ({@code cnl run --save-model}, {@link ArmModelFile}),
 * {@code --goal x,y} ({@code x,y,z} for a spatial arm), repeatable: for each goal it prints the joint
 * angles proposed (radians), the point the arm reaches with them and the distance to the goal, also
 * as a percentage of the reach diameter. For a saved reacher ({@code cnl run --exploitation jacobian
 * --save-model}, {@link ReacherFile}: an arm or a URDF chain), {@code --goal} of the task's
 * coordinates: the posture its open loop proposes (the Jacobian method, nothing executed), the point
 * reached and the error (metres for a chain). For a table model ({@code cnl learn}),
 * {@code --data QUERY.csv --out PREDICTIONS.csv} ({@link TablePredict}): the query's input columns
 * are read by name (other columns are ignored, and may hold text) and the output file repeats the
 * columns of {@code --keep}, then the inputs, then adds one column per output, named as the outputs.
 *
 * <p>Everything is checked before any work: a missing or refused model file, a file holding a
 * learner alone (no task), the options of the other kind of model, a malformed goal or query file,
 * an output that cannot be written: one line and exit code 2, and no output file.
 */
@Command(name = "predict", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Answers from a saved model: goals of an arm model (joint angles in radians, point reached,"
                + " error), "
                + "or a CSV of inputs for a table model (a CSV of predictions).")
final class PredictCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Option(names = "--model", required = true, paramLabel = "FILE",
            description = "a model saved by 'cnl run --save-model' or 'cnl learn --save-model' (with 'cnl run"
                    + " --exploitation jacobian', a reacher: goals answered by the Jacobian method)")
    private Path model;

    @Option(names = "--goal", paramLabel = "X,Y[,Z]",
            description = "arm model: a point to reach, in the arm's length unit; repeat for several goals")
    private List<String> goals = new ArrayList<>();

    @Option(names = "--data", paramLabel = "QUERY.csv", description = "table model: the inputs to predict from")
    private Path data;

    @Option(names = "--task", paramLabel = "planar|spatial|urdf|table",
            description = "the kind of model expected (optional): refused if the model file holds another task")
    private String task;

    @Option(names = "--out", paramLabel = "PREDICTIONS.csv",
            description = "table model: where to write the inputs and the predicted outputs ('-': standard output)")
    private Path out;

    @Option(names = "--keep", paramLabel = "id,...", split = ",",
            description = "table model: columns of the query to carry into the predictions, before the inputs")
    private List<String> keep = new ArrayList<>();

    @Option(names = "--answer", paramLabel = "paper|pooled",
            description = "table model: the best context (paper) or the nearest contexts pooled (pooled);"
                    + " default: the model's own")
    private AnswerMode answer;

    @Mixin
    private CsvOptions csv = new CsvOptions();

    /** For picocli. */
    public PredictCommand() {
    }

    /**
     * @return 0 once answered, 2 if an input is refused (one line on the error stream)
     * @throws IOException if the predictions cannot be written after the checks
     */
    @Override
    public Integer call() throws IOException {
        LearnerFile.Contents contents;
        try {
            contents = LearnerFile.readContents(model);
        } catch (InvalidLearnerFileException e) {
            return UserFiles.refuse(spec, e.getMessage());
        } catch (IOException e) {
            return UserFiles.refuse(spec, FileErrors.unreadable("model file", model, e));
        } catch (IllegalStateException e) {
            return UserFiles.refuse(spec, e.getMessage());
        }
        if (ReacherFile.KIND.equals(contents.kind())) {
            try {
                return reacher(ReacherFile.of(model, contents));
            } catch (InvalidLearnerFileException e) {
                return UserFiles.refuse(spec, e.getMessage());
            }
        }
        if (!LearnerFile.LEARNER.equals(contents.kind())) {
            return UserFiles.refuse(spec, model + " is a learner file of kind \"" + contents.kind() + "\", which"
                    + " 'cnl predict' does not answer (it answers models and saved reachers)");
        }
        if (contents.task().isEmpty()) {
            return UserFiles.refuse(spec, model + " holds a learner alone, without the description of its task"
                    + " (which inputs and outputs it learnt): save models with 'cnl learn --save-model' or"
                    + " 'cnl run --save-model'");
        }
        TaskDescription description = new TaskDescription(contents.task());
        String kind = description.task();
        if (task != null && !task.equals(kind)) {
            return UserFiles.refuse(spec, "--task " + task + " was given, but " + model + " is a model of task \""
                    + kind + "\"");
        }
        if (ArmTask.PLANAR.equals(kind) || ArmTask.SPATIAL.equals(kind)) {
            try {
                return arm(ArmModelFile.of(model, contents));
            } catch (InvalidLearnerFileException e) {
                return UserFiles.refuse(spec, e.getMessage());
            }
        }
        if (TableTask.TABLE.equals(kind)) {
            return new TablePredict(spec, csv).run(model, contents, data, out, keep, goals, answer);
        }
        return UserFiles.refuse(spec, model + " is a model of task \"" + kind + "\", which 'cnl predict' does not"
                + " answer (it answers " + String.join(", ", TaskCatalog.standard().kinds()) + ")");
    }

    /** A saved reacher: each goal answered by its open loop (the Jacobian method), nothing executed. */
    private int reacher(ReacherModel saved) {
        String kind = saved.task().description().task();
        if (task != null && !task.equals(kind)) {
            return UserFiles.refuse(spec, "--task " + task + " was given, but " + model + " is a reacher of task \""
                    + kind + "\"");
        }
        Reacher reacher = saved.reacher();
        if (data != null || out != null || answer != null || !keep.isEmpty()) {
            return UserFiles.refuse(spec, model + " is a saved reacher of " + reacher.joints() + " joints (task " + kind
                    + "): give --goal; --data, --out, --answer and --keep are for table models");
        }
        int d = reacher.taskDimension();
        if (goals.isEmpty()) {
            throw new ParameterException(spec.commandLine(), model + " is a saved reacher: give at least one --goal "
                    + (d == 2 ? "X,Y" : "X,Y,Z"));
        }
        List<double[]> points = new ArrayList<>(goals.size());
        for (String goal : goals) {
            points.add(parseGoal(goal, d));
        }
        if (reacher.situations() == 0) {
            return UserFiles.refuse(spec, model + " holds a reacher that has learnt nothing yet");
        }
        boolean chain = saved.task() instanceof ChainTask;
        ReachableSet reachable = saved.reachable();
        PrintWriter printer = spec.commandLine().getOut();
        for (double[] goal : points) {
            double[] posture = reacher.openLoop().solve(goal);
            double[] reached = saved.kinematics().position(posture);
            double s = 0;
            for (int i = 0; i < d; i++) {
                s += (goal[i] - reached[i]) * (goal[i] - reached[i]);
            }
            double error = Math.sqrt(s);
            StringBuilder line = new StringBuilder("goal (");
            for (int i = 0; i < d; i++) {
                line.append(i == 0 ? "" : ", ").append(goal[i]);
            }
            line.append(chain ? "): joints [" : "): angles [");
            for (int k = 0; k < posture.length; k++) {
                line.append(k == 0 ? "" : ", ").append(number(posture[k], 6));
            }
            line.append(chain ? "] (" + String.join(", ", saved.jointNames()) + "), reached (" : "] rad, reached (");
            for (int i = 0; i < d; i++) {
                line.append(i == 0 ? "" : ", ").append(number(reached[i], 6));
            }
            line.append("), error ").append(number(error, 6)).append(chain ? " m (" : " (")
                    .append(number(100 * error / reachable.diameter(), 4)).append("% of the reachable diameter)");
            if (!reachable.contains(goal)) {
                line.append(", goal outside the reachable zone");
            }
            printer.println(line);
        }
        printer.flush();
        return 0;
    }

    private int arm(ArmModel armModel) {
        ArmTask task = armModel.task();
        if (data != null || out != null) {
            return UserFiles.refuse(spec, model + " is a model of a " + task.description().task() + " arm of "
                    + task.joints() + " joints: give --goal, not --data or --out");
        }
        if (answer != null || !keep.isEmpty()) {
            return UserFiles.refuse(spec, model + " is a model of a " + task.description().task() + " arm: --answer and"
                    + " --keep are for table models");
        }
        int d = task.goalLength();
        if (goals.isEmpty()) {
            throw new ParameterException(spec.commandLine(), model + " is a model of a " + task.description().task()
                    + " arm: give at least one --goal " + (d == 2 ? "X,Y" : "X,Y,Z"));
        }
        List<double[]> points = new ArrayList<>(goals.size());
        for (String goal : goals) {
            points.add(parseGoal(goal, d));
        }
        if (armModel.learner().snapshot().size() == 0) {
            return UserFiles.refuse(spec, model + " holds a learner that has learnt nothing yet");
        }
        TaskLearner learner = TaskLearner.of(armModel.learner());
        PrintWriter printer = spec.commandLine().getOut();
        for (double[] goal : points) {
            printer.println(answer(task, learner, goal));
        }
        printer.flush();
        return 0;
    }

    private static String answer(ArmTask task, TaskLearner learner, double[] goal) {
        Answer a = learner.answer(task.query(goal));
        double[] angles = task.posture(a);
        double[] reached = task.arm().position(angles);
        double error = task.error(goal, a) * task.reach().diameter();
        StringBuilder line = new StringBuilder("goal (");
        for (int i = 0; i < goal.length; i++) {
            line.append(i == 0 ? "" : ", ").append(goal[i]);
        }
        line.append("): angles [");
        for (int k = 0; k < angles.length; k++) {
            line.append(k == 0 ? "" : ", ").append(number(angles[k], 6));
        }
        line.append("] rad, reached (");
        for (int i = 0; i < reached.length; i++) {
            line.append(i == 0 ? "" : ", ").append(number(reached[i], 6));
        }
        line.append("), error ").append(number(error, 6)).append(" (")
                .append(number(100 * error / task.reach().diameter(), 4)).append("% of the reachable diameter)");
        if (!task.reachable(goal)) {
            line.append(", goal outside the reachable zone");
        }
        return line.toString();
    }

    /**
     * @param v a number
     * @param digits the digits after the point
     * @return v with that many digits after the point, or in scientific notation from 10^6 on, so that
     *     an answer far outside the arm's reach stays readable
     */
    static String number(double v, int digits) {
        return String.format(Locale.ROOT, Math.abs(v) < 1e6 ? "%." + digits + "f" : "%." + digits + "e", v);
    }

    /** Refuses a goal beyond what a learner takes, as {@code learn} refuses such a value in its table. */
    private double[] withinBound(String text, double[] goal) {
        for (double g : goal) {
            if (Math.abs(g) > ContextLearner.MAX_MAGNITUDE) {
                throw new ParameterException(spec.commandLine(), "--goal " + text + " is beyond the "
                        + ContextLearner.MAX_MAGNITUDE + " in magnitude that a learner takes; the arm reaches"
                        + " within its length of its base");
            }
        }
        return goal;
    }

    private double[] parseGoal(String text, int dimension) {
        String[] parts = text.split(",", -1);
        if (parts.length == dimension) {
            double[] goal = new double[dimension];
            boolean ok = true;
            for (int i = 0; i < dimension && ok; i++) {
                try {
                    goal[i] = Double.parseDouble(parts[i].trim());
                    ok = Double.isFinite(goal[i]);
                } catch (NumberFormatException e) {
                    ok = false;
                }
            }
            if (ok) {
                return withinBound(text, goal);
            }
        }
        String form = dimension == 2 ? "two finite numbers x,y (e.g. --goal 20,-5.5)"
                : "three finite numbers x,y,z (e.g. --goal 20,-5.5,10)";
        throw new ParameterException(spec.commandLine(), "--goal must be " + form + ", got '" + text + "'");
    }
}
