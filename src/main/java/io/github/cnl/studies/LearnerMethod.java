package io.github.cnl.studies;

import io.github.cnl.core.LearnerConfig;
import io.github.cnl.experiment.Cell;
import io.github.cnl.tasks.Episode;
import io.github.cnl.tasks.EpisodeOutcome;
import io.github.cnl.tasks.EpisodeTrace;
import io.github.cnl.tasks.Protocol;
import io.github.cnl.tasks.arm.AnswerRule;
import io.github.cnl.tasks.arm.KinematicTask;
import io.github.cnl.tasks.arm.LearnerInverseModel;
import io.github.cnl.tasks.arm.PlanarArm;
import java.util.List;
import java.util.Objects;

/**
 * The context learner, open loop: without cooperation (k_N = 0) or with the best k_N of the arm
 * ({@link ArmAxes#BEST_NEIGHBORHOOD}). On the planar arm a {@link LearnerInverseModel} answering by the
 * rule of the cell's exploitation ({@link ExploitationMethod#learnerRule()}: the paper's or the
 * original's); on another arm the
 * task-generic {@link Episode} of the same postures and goals (the paper's rule).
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
        if (data.planar() != null) {
            return data.planar().answer(model(cell, data.planar().arm(), data.seed()));
        }
        KinematicTask task = data.task();
        int goals = cell.get(ArmAxes.EXPLOIT);
        EpisodeTrace trace = new Episode(learnerConfig(cell, task, neighborhood(cell, task.arm().joints())),
                task, new Protocol(cell.get(ArmAxes.TRAIN), goals, 1), data.seed()).trace();
        EpisodeOutcome o = trace.outcome();
        return new AnsweredGoals(trace.errors(), o.learningSeconds(), o.exploitationSeconds() * 1e3 / goals);
    }

    /**
     * {@return the planar arm's untrained learner of this method, answering by the cell's exploitation's rule}
     *
     * @param cell the comparison's cell
     * @param arm the planar arm
     * @param episodeSeed the episode's seed (the learner takes {@link LearnerInverseModel#learnerSeed})
     */
    LearnerInverseModel model(Cell cell, PlanarArm arm, long episodeSeed) {
        AnswerRule rule = AnswerMethods.exploitationOf(cell).learnerRule().orElseThrow();
        return new LearnerInverseModel(name, arm, new LearnerInverseModel.Parameters(cell.get(ArmAxes.PRECISION),
                neighborhood(cell, arm.joints()), cell.get(ArmAxes.ERROR_MARGIN), cell.get(ArmAxes.ENDOGENOUS_WEIGHT),
                LearnerInverseModel.learnerSeed(episodeSeed)), rule, config -> ArmStudies.withOptions(config, cell));
    }

    /**
     * @param cell a cell with the learner's values
     * @param task the task, not the planar arm's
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
