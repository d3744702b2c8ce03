/* Link and step: a craft with gravity and a model of your own, stepped at 100 Hz.
 * Build: cc link_and_step.c $(pkg-config --cflags --libs wise) -o link_and_step */
#include <stdio.h>
#include <wise/wise.h>

/* A force model: lift that balances the weight, and a drag that grows with speed. */
static wise_status lift_and_drag(void *ctx, const wise_condition *c, wise_wrench *out)
{
    double k = *(const double *)ctx; /* drag constant, N s^2/m^2 */
    wise_wrench w = {{-k * c->airspeed * c->vel_body.x, 0.0, -c->mass * c->g}, {0.0, 0.0, 0.0}};
    *out = w;
    return WISE_OK;
}

int main(void)
{
    wise_craft_def def = wise_craft_def_default();
    wise_craft *craft = NULL;
    wise_state *state = NULL;
    wise_model model = wise_model_default(), gravity = wise_model_gravity();
    double drag_k = 0.5, t = 0.0;
    wise_vec3 pos, vel = {40.0, 0.0, 0.0};
    wise_status st;
    int i;

    def.mass = 3200.0;
    def.inertia.ixx = 9242.0; def.inertia.iyy = 31513.0; def.inertia.izz = 37088.0;
    if ((st = wise_craft_create(&def, &craft)) != WISE_OK) {
        fprintf(stderr, "craft: %s\n", wise_status_str(st));
        return 1;
    }
    model.name = "lift-and-drag";
    model.ctx = &drag_k;
    model.wrench = lift_and_drag;
    wise_craft_set_model(craft, WISE_SLOT_AERO, &model);
    wise_craft_set_model(craft, WISE_SLOT_GRAVITY, &gravity);

    wise_state_create(craft, &state);
    wise_state_set_vel_body(state, vel);
    for (i = 0; i < 1000 && st == WISE_OK; i++) st = wise_step(craft, state, 0.01);
    if (st != WISE_OK) fprintf(stderr, "step: %s\n", wise_status_str(st));
    wise_state_get_time(state, &t);
    wise_state_get_pos_ned(state, &pos);
    wise_state_get_vel_body(state, &vel);
    printf("libwise %s: t = %.2f s, x = %.2f m, z = %.4f m, u = %.3f m/s\n", wise_version_string(),
           t, pos.x, pos.z, vel.x);
    wise_state_destroy(state);
    wise_craft_destroy(craft);
    return st == WISE_OK ? 0 : 1;
}
