package io.github.cnl.studies;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.experiment.Cell;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.EpisodeOutcome;
import io.github.cnl.tasks.EpisodeTrace;
import io.github.cnl.tasks.Protocol;
import io.github.cnl.tasks.arm.AngleUnit;
import io.github.cnl.tasks.arm.ArmTask;
import io.github.cnl.tasks.arm.KinematicTask;
import java.util.List;
import java.util.Objects;

/**
 * The context learner, open loop: without cooperation (k_N = 0) or with the best k_N of the arm
 * ({@link ArmAxes#BEST_NEIGHBORHOOD}), run as the task-generic {@link Episode} of the episode data's
 * postures and goals, on every arm; on the planar arm it answers by the rule of the cell's
 * exploitation ({@link ExploitationMethod#learnerRule()}: the paper's or the original's).
 */
final class LearnerMethod implements AnswerMethod {

    private final String name;
    private final boolean best;
    private final List<String> aliases;

    /**
     * @param name the method's name
     * @param best whether k_N is the arm's best ({@link ArmAxes#BEST_NEIGHBORHOOD}), else 0
     * @param aliases the other names of the method
     */
    LearnerMethod(String name, boolean best, List<String> aliases) {
        this.name = Objects.requireNonNull(name, "name");
        this.best = best;
        this.aliases = List.copyOf(aliases);
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public List<String> aliases() {
        return aliases;
    }

    @Override
    public String neighborhood(Cell cell) {
        return Double.toString(neighborhood(cell, cell.get(ArmAxes.JOINTS)));
    }

    private double neighborhood(Cell cell, int joints) {
        return best ? cell.get(ArmAxes.BEST_NEIGHBORHOOD).of(joints) : 0.0;
    }

    @Override
    public AnsweredGoals evaluate(Cell cell, AnswerData data) {
        int goals = cell.get(ArmAxes.EXPLOIT);
        EpisodeTrace trace = episode(cell, data).trace();
        EpisodeOutcome o = trace.outcome();
        return new AnsweredGoals(trace.errors(), o.learningSeconds(), o.exploitationSeconds() * 1e3 / goals);
    }

    /**
     * {@return the task-generic episode of this method on the episode data: the cell's learner with
     *     this method's k_N, the data's task (for the planar arm its task answered by the rule of the
     *     cell's exploitation, {@link ExploitationMethod#learnerRule()}: the paper's or the
     *     original's), the data's counts and seed, so that it learns and answers the data's postures
     *     and goals}
     *
     * @param cell the comparison's cell
     * @param data the episode data
     */
    Episode episode(Cell cell, AnswerData data) {
        KinematicTask task = data.planar() != null ? ArmTask.planar(data.planar().arm().joints(),
                cell.get(ArmAxes.ARM_LENGTH), AngleUnit.CENTIRADIAN, cell.get(ArmAxes.GOALS))
                .withAnswerRule(AnswerMethods.exploitationOf(cell).learnerRule().orElseThrow()) : data.task();
        return new Episode(learnerConfig(cell, task, neighborhood(cell, task.arm().joints())), task,
                new Protocol(cell.get(ArmAxes.TRAIN), cell.get(ArmAxes.EXPLOIT), 1), data.seed());
    }

    /**
     * @param cell a cell with the learner's values
     * @param task the task
     * @param neighborhood the learner's k_N
     * @return the learner's configuration (its seed is set by {@link Episode})
     */
    static LearnerConfig learnerConfig(Cell cell, KinematicTask task, double neighborhood) {
        return ArmStudies.withOptions(LearnerConfig.builder().perceptions(task.perceptions())
                .errorMargin(ArmStudies.errorMargin(cell, task)).precisionRange(cell.get(ArmAxes.PRECISION))
                .neighborhoodMultiplier(neighborhood).endogenousWeight(cell.get(ArmAxes.ENDOGENOUS_WEIGHT))
                .learningWeight(LearnerConfig.DEFAULT_LEARNING_WEIGHT).build(), cell);
    }
}
