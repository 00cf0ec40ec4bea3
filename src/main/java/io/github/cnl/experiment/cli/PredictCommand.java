package io.github.cnl.experiment.cli;

import io.github.cnl.tasks.arm.InverseKinematicsTask;
import io.github.cnl.tasks.arm.PlanarArm;
import io.github.cnl.tasks.arm.Point2;
import io.github.cnl.tasks.arm.ReachableZone;
import io.github.cnl.core.Exploitation;
import io.github.cnl.persist.ArmModel;
import io.github.cnl.persist.ArmModelFile;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/**
 * {@code cnl predict --model FILE --goal x,y [--goal x,y ...]}: answers goals with a saved arm model
 * (a learner file and its {@code FILE.arm.json} sidecar, see {@link ArmModelFile}). For each goal it
 * prints the joint angles the learner proposes (radians), the point the arm reaches with them
 * (forward kinematics of the arm of equal segments) and the distance to the goal, also as a fraction
 * of the reachable diameter. Exit codes: 0 answered, 1 the model cannot be read, 2 bad options.
 */
@Command(name = "predict", mixinStandardHelpOptions = true,
        description = "Answers goals with a saved arm model: joint angles, point reached and error.")
public final class PredictCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Option(names = "--model", required = true, paramLabel = "FILE",
            description = "a model saved with ArmModelFile; its arm is read from FILE.arm.json")
    private Path model;

    @Option(names = "--goal", required = true, paramLabel = "X,Y",
            description = "a point to reach, in the arm's length unit; repeat for several goals")
    private List<String> goals = new ArrayList<>();

    /** For picocli. */
    public PredictCommand() {
    }

    /**
     * @return 0 once every goal is answered, 1 if the model cannot be read or answer
     * @throws ParameterException if a goal is not two finite numbers
     */
    @Override
    public Integer call() {
        List<Point2> points = new ArrayList<>(goals.size());
        for (String goal : goals) {
            points.add(parseGoal(goal));
        }
        ArmModel armModel;
        try {
            armModel = ArmModelFile.read(model);
        } catch (NoSuchFileException e) {
            return failure(e.getFile() + " does not exist");
        } catch (IOException | IllegalStateException e) {
            return failure(e.getMessage());
        }
        if (armModel.learner().snapshot().size() == 0) {
            return failure(model + " holds a learner that has learnt nothing yet");
        }
        PrintWriter out = spec.commandLine().getOut();
        InverseKinematicsTask task = armModel.task();
        for (Point2 goal : points) {
            out.println(answer(armModel, task, goal));
        }
        out.flush();
        return 0;
    }

    private int failure(String message) {
        PrintWriter err = spec.commandLine().getErr();
        err.println(spec.qualifiedName() + ": " + message);
        err.flush();
        return 1;
    }

    private static String answer(ArmModel armModel, InverseKinematicsTask task, Point2 goal) {
        Exploitation e = armModel.learner().exploit(InverseKinematicsTask.goalIndices(), task.goal(goal));
        double[] angles = task.posture(e);
        PlanarArm arm = task.arm();
        Point2 reached = arm.endEffector(angles);
        ReachableZone zone = arm.reachableZone();
        double error = goal.distance(reached);
        StringBuilder line = new StringBuilder();
        line.append(String.format(Locale.ROOT, "goal (%s, %s): angles [", goal.x(), goal.y()));
        for (int k = 0; k < angles.length; k++) {
            line.append(k == 0 ? "" : ", ").append(String.format(Locale.ROOT, "%.6f", angles[k]));
        }
        line.append(String.format(Locale.ROOT, "] rad, reached (%.6f, %.6f), error %.6f (%.4f%% of the reachable"
                + " diameter)", reached.x(), reached.y(), error, 100 * error / zone.diameter()));
        if (!zone.contains(goal)) {
            line.append(", goal outside the reachable zone");
        }
        return line.toString();
    }

    private Point2 parseGoal(String text) {
        String[] parts = text.split(",", -1);
        if (parts.length == 2) {
            try {
                double x = Double.parseDouble(parts[0].trim());
                double y = Double.parseDouble(parts[1].trim());
                if (Double.isFinite(x) && Double.isFinite(y)) {
                    return new Point2(x, y);
                }
            } catch (NumberFormatException e) {
                // reported below
            }
        }
        throw new ParameterException(spec.commandLine(),
                "--goal must be two finite numbers x,y (e.g. --goal 20,-5.5), got '" + text + "'");
    }
}
