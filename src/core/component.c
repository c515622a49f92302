/* The design model: the component tree, defaults of each kind, and validation of parameters. */
#include "num-priv.h"
#include <math.h>
#include <string.h>
#include "ogive/component.h"
#include "ogive/geometry.h"
#include "pool-priv.h"

/* ==== names, finishes, clusters ==================================================================== */

static const char *const kind_names[OG_KIND_COUNT] = {
    "", "rocket", "stage", "nosecone", "transition", "bodytube", "trapezoidfinset", "ellipticalfinset",
    "freeformfinset", "tubefinset", "launchlug", "railbutton", "innertube", "tubecoupler",
    "centeringring", "bulkhead", "engineblock", "masscomponent", "shockcord", "parachute", "streamer",
};

const char *og_kind_name(og_kind kind)
{
    if ((unsigned)kind >= (unsigned)OG_KIND_COUNT)
        return "";
    return kind_names[kind];
}

og_real og_finish_roughness(og_finish finish)
{
    switch (finish) {
    case OG_FINISH_ROUGH: return (og_real)500e-6;
    case OG_FINISH_UNFINISHED: return (og_real)150e-6;
    case OG_FINISH_SMOOTH: return (og_real)20e-6;
    case OG_FINISH_POLISHED: return (og_real)2e-6;
    case OG_FINISH_NORMAL:
    case OG_FINISH_COUNT:
        break;
    }
    return (og_real)60e-6;
}

int og_cluster_count(og_cluster cluster)
{
    static const int counts[OG_CLUSTER_COUNT] = { 1, 2, 3, 3, 4, 4, 5, 6, 6, 7, 8, 9 };
    if ((unsigned)cluster >= (unsigned)OG_CLUSTER_COUNT)
        return 0;
    return counts[cluster];
}

/* Tubes of a cluster touch their neighbours: positions are in tube diameters. Rings of n tubes sit on
 * a circle of radius 1 / (2 og_sin(pi/n)); rows are spaced one diameter apart. */
og_status og_cluster_position(og_cluster cluster, int i, og_real *y, og_real *z)
{
    og_num py = 0.0, pz = 0.0;
    int n = og_cluster_count(cluster);

    if (n == 0 || i < 0 || i >= n)
        return OG_ERR_RANGE;
    switch (cluster) {
    case OG_CLUSTER_SINGLE:
        break;
    case OG_CLUSTER_DOUBLE:
    case OG_CLUSTER_3_ROW:
    case OG_CLUSTER_4_ROW:
        py = (og_num)i - 0.5 * (og_num)(n - 1);
        break;
    case OG_CLUSTER_6_ROW: /* two rows of three */
        py = (og_num)(i % 3) - 1.0;
        pz = (i < 3) ? -0.5 : 0.5;
        break;
    case OG_CLUSTER_9_SQUARE:
        py = (og_num)(i % 3) - 1.0;
        pz = (og_num)(i / 3) - 1.0;
        break;
    case OG_CLUSTER_7_RING:
        if (i > 0) {
            og_num a = 2.0 * OG_PI * (og_num)(i - 1) / 6.0;
            py = og_cos(a);
            pz = og_sin(a);
        }
        break;
    default: {
        og_num r = 0.5 / og_sin(OG_PI / (og_num)n);
        og_num a = 2.0 * OG_PI * (og_num)i / (og_num)n;
        py = r * og_cos(a);
        pz = r * og_sin(a);
        break;
    }
    }
    if (y)
        *y = (og_real)py;
    if (z)
        *z = (og_real)pz;
    return OG_OK;
}

/* ==== defaults ====================================================================================== */

static void set_material(og_material *m, og_material_type type, og_num density, og_text_ref name)
{
    m->type = (uint8_t)type;
    m->density = (og_real)density;
    m->name = name;
}

og_status og_component_defaults(og_component *c, og_kind kind)
{
    if (!c || (unsigned)kind - 1u >= (unsigned)OG_KIND_COUNT - 1u)
        return OG_ERR_INVALID;
    memset(c, 0, sizeof *c);
    c->kind = (uint8_t)kind;
    c->parent = c->first_child = c->next_sibling = OG_NONE;
    c->name = OG_BUILTIN_KIND(kind);
    c->axial_method = OG_AXIAL_TOP;
    c->finish = OG_FINISH_NORMAL;
    set_material(&c->material, OG_MATERIAL_BULK, 680.0, OG_BUILTIN_CARDBOARD);

    switch (kind) {
    case OG_KIND_ROCKET:
        break;
    case OG_KIND_STAGE:
        c->axial_method = OG_AXIAL_AFTER;
        c->u.stage.separation_event = OG_EVENT_UPPER_IGNITION;
        break;
    case OG_KIND_NOSE_CONE:
    case OG_KIND_TRANSITION: {
        og_transition *t = &c->u.transition;
        c->axial_method = OG_AXIAL_AFTER;
        set_material(&c->material, OG_MATERIAL_BULK, 1050.0, OG_BUILTIN_POLYSTYRENE);
        t->shape = (uint8_t)(kind == OG_KIND_NOSE_CONE ? OG_SHAPE_OGIVE : OG_SHAPE_CONICAL);
        t->shape_parameter = (og_real)(kind == OG_KIND_NOSE_CONE ? 1.0 : 0.0);
        t->clipped = 1;
        t->length = (og_real)(kind == OG_KIND_NOSE_CONE ? 0.1 : 0.05);
        t->fore_radius = (og_real)(kind == OG_KIND_NOSE_CONE ? 0.0 : 0.0125);
        t->fore_radius_auto = (uint8_t)(kind == OG_KIND_TRANSITION);
        t->aft_radius = (og_real)(kind == OG_KIND_NOSE_CONE ? 0.0125 : 0.025);
        t->aft_radius_auto = (uint8_t)(kind == OG_KIND_NOSE_CONE);
        t->thickness = (og_real)0.002;
        break;
    }
    case OG_KIND_BODY_TUBE:
        c->axial_method = OG_AXIAL_AFTER;
        c->u.body_tube.length = (og_real)0.3;
        c->u.body_tube.outer_radius = (og_real)0.0125;
        c->u.body_tube.radius_auto = 1;
        c->u.body_tube.thickness = (og_real)0.001;
        c->u.body_tube.mount.ignition_event = OG_EVENT_AUTOMATIC;
        break;
    case OG_KIND_TRAPEZOID_FINS:
    case OG_KIND_ELLIPTICAL_FINS:
    case OG_KIND_FREEFORM_FINS: {
        og_fins *f = &c->u.fins;
        c->axial_method = OG_AXIAL_BOTTOM;
        f->count = 3;
        f->root_chord = (og_real)0.05;
        f->tip_chord = (og_real)0.05;
        f->height = (og_real)0.03;
        f->sweep_length = (og_real)0.025;
        f->thickness = (og_real)0.003;
        f->fillet_density = (og_real)680.0;
        if (kind == OG_KIND_FREEFORM_FINS) {
            f->point_count = 4; /* (0,0) (25,50) (75,50) (50,0) mm, pool.c */
            f->point_first = OG_FIN_POINTS_DEFAULT;
        }
        break;
    }
    case OG_KIND_TUBE_FINS:
        c->axial_method = OG_AXIAL_BOTTOM;
        c->u.tube_fins.count = 6;
        c->u.tube_fins.length = (og_real)0.08;
        c->u.tube_fins.outer_radius = (og_real)0.0125;
        c->u.tube_fins.radius_auto = 1;
        c->u.tube_fins.thickness = (og_real)0.0003;
        break;
    case OG_KIND_LAUNCH_LUG:
        c->axial_method = OG_AXIAL_MIDDLE;
        c->u.launch_lug.outer_radius = (og_real)0.0035;
        c->u.launch_lug.thickness = (og_real)0.001;
        c->u.launch_lug.length = (og_real)0.035;
        c->u.launch_lug.instances = 1;
        break;
    case OG_KIND_RAIL_BUTTON: {
        og_rail_button *b = &c->u.rail_button;
        c->axial_method = OG_AXIAL_MIDDLE;
        set_material(&c->material, OG_MATERIAL_BULK, 1420.0, OG_BUILTIN_DELRIN);
        b->outer_diameter = (og_real)0.0097;
        b->inner_diameter = (og_real)0.008;
        b->height = (og_real)0.0097;
        b->base_height = (og_real)0.002;
        b->flange_height = (og_real)0.002;
        b->instances = 1;
        break;
    }
    case OG_KIND_INNER_TUBE:
    case OG_KIND_TUBE_COUPLER:
    case OG_KIND_CENTERING_RING:
    case OG_KIND_BULKHEAD:
    case OG_KIND_ENGINE_BLOCK: {
        og_ring *r = &c->u.ring;
        r->instances = 1;
        r->cluster = OG_CLUSTER_SINGLE;
        r->cluster_scale = (og_real)1.0;
        r->mount.ignition_event = OG_EVENT_AUTOMATIC;
        r->outer_auto = (uint8_t)(kind != OG_KIND_INNER_TUBE);
        r->uses_thickness = (uint8_t)(kind == OG_KIND_INNER_TUBE || kind == OG_KIND_TUBE_COUPLER ||
                                      kind == OG_KIND_ENGINE_BLOCK);
        switch (kind) {
        case OG_KIND_INNER_TUBE:
            c->axial_method = OG_AXIAL_BOTTOM;
            r->length = (og_real)0.07;
            r->outer_radius = (og_real)0.0095;
            r->thickness = (og_real)0.0005;
            break;
        case OG_KIND_TUBE_COUPLER:
            r->length = (og_real)0.06;
            r->outer_radius = (og_real)0.0115;
            r->thickness = (og_real)0.001;
            break;
        case OG_KIND_CENTERING_RING:
            r->length = (og_real)0.002;
            r->outer_radius = (og_real)0.0115;
            r->inner_radius = (og_real)0.0095;
            r->inner_auto = 1;
            break;
        case OG_KIND_BULKHEAD:
            r->length = (og_real)0.005;
            r->outer_radius = (og_real)0.0115;
            break;
        default: /* engine block */
            r->length = (og_real)0.005;
            r->outer_radius = (og_real)0.0095;
            r->thickness = (og_real)0.003;
            break;
        }
        break;
    }
    case OG_KIND_MASS:
        c->u.mass.packed.length = (og_real)0.025;
        c->u.mass.packed.radius = (og_real)0.0125;
        c->u.mass.mass = (og_real)0.05;
        break;
    case OG_KIND_SHOCK_CORD:
        set_material(&c->material, OG_MATERIAL_LINE, 0.0018, OG_BUILTIN_ELASTIC);
        c->u.shock_cord.packed.length = (og_real)0.05;
        c->u.shock_cord.packed.radius = (og_real)0.006;
        c->u.shock_cord.cord_length = (og_real)0.4;
        break;
    case OG_KIND_PARACHUTE: {
        og_parachute *p = &c->u.parachute;
        set_material(&c->material, OG_MATERIAL_SURFACE, 0.067, OG_BUILTIN_RIPSTOP);
        p->packed.length = (og_real)0.042;
        p->packed.radius = (og_real)0.009;
        p->diameter = (og_real)0.3;
        p->cd = (og_real)0.8;
        p->cd_auto = 1;
        p->line_count = 6;
        p->line_length = (og_real)0.3;
        set_material(&p->line_material, OG_MATERIAL_LINE, 0.0018, OG_BUILTIN_ELASTIC);
        p->deploy.event = OG_EVENT_EJECTION;
        p->deploy.altitude = (og_real)200.0;
        break;
    }
    case OG_KIND_STREAMER: {
        og_streamer *s = &c->u.streamer;
        set_material(&c->material, OG_MATERIAL_SURFACE, 0.025, OG_BUILTIN_POLYETHYLENE);
        s->packed.length = (og_real)0.025;
        s->packed.radius = (og_real)0.0125;
        s->strip_length = (og_real)0.5;
        s->strip_width = (og_real)0.05;
        s->cd = (og_real)0.6;
        s->cd_auto = 1;
        s->deploy.event = OG_EVENT_EJECTION;
        s->deploy.altitude = (og_real)200.0;
        break;
    }
    case OG_KIND_NONE:
    case OG_KIND_COUNT:
        return OG_ERR_INVALID;
    }
    return OG_OK;
}

/* ==== which kind goes where ========================================================================= */

static int is_body(og_kind k)
{
    return k == OG_KIND_NOSE_CONE || k == OG_KIND_TRANSITION || k == OG_KIND_BODY_TUBE;
}

static int is_internal(og_kind k)
{
    switch (k) {
    case OG_KIND_INNER_TUBE: case OG_KIND_TUBE_COUPLER: case OG_KIND_CENTERING_RING:
    case OG_KIND_BULKHEAD: case OG_KIND_ENGINE_BLOCK: case OG_KIND_MASS: case OG_KIND_SHOCK_CORD:
    case OG_KIND_PARACHUTE: case OG_KIND_STREAMER:
        return 1;
    default:
        return 0;
    }
}

static int is_fin(og_kind k)
{
    return k == OG_KIND_TRAPEZOID_FINS || k == OG_KIND_ELLIPTICAL_FINS || k == OG_KIND_FREEFORM_FINS ||
           k == OG_KIND_TUBE_FINS;
}

int og_kind_allowed(og_kind parent, og_kind child)
{
    switch (parent) {
    case OG_KIND_ROCKET:
        return child == OG_KIND_STAGE;
    case OG_KIND_STAGE:
        return is_body(child);
    case OG_KIND_BODY_TUBE:
        return is_fin(child) || is_internal(child) || child == OG_KIND_LAUNCH_LUG ||
               child == OG_KIND_RAIL_BUTTON;
    case OG_KIND_NOSE_CONE:
    case OG_KIND_TRANSITION:
        return is_fin(child) || is_internal(child) || child == OG_KIND_LAUNCH_LUG ||
               child == OG_KIND_RAIL_BUTTON;
    case OG_KIND_INNER_TUBE:
    case OG_KIND_TUBE_COUPLER:
        return is_internal(child);
    default:
        return 0;
    }
}

/* ==== the tree ====================================================================================== */

og_status og_rocket_init(og_rocket *rocket, const char *name)
{
    og_component *root;

    memset(rocket, 0, sizeof *rocket);
    rocket->text_used = 1; /* text[0]: the NUL of "" */
    rocket->reference_type = OG_REFERENCE_MAXIMUM;
    rocket->default_config = -1;
    root = &rocket->components[0];
    (void)og_component_defaults(root, OG_KIND_ROCKET);
    root->axial_method = OG_AXIAL_ABSOLUTE;
    rocket->name = root->name; /* "Rocket" */
    rocket->count = 1;
    return name ? og_rocket_set_name(rocket, OG_ROOT, name, NULL) : OG_OK;
}

og_component *og_rocket_get(og_rocket *rocket, uint16_t index)
{
    if (!rocket || index >= OG_MAX_COMPONENTS || rocket->components[index].kind == OG_KIND_NONE)
        return NULL;
    return &rocket->components[index];
}

const og_component *og_rocket_cget(const og_rocket *rocket, uint16_t index)
{
    if (!rocket || index >= OG_MAX_COMPONENTS || rocket->components[index].kind == OG_KIND_NONE)
        return NULL;
    return &rocket->components[index];
}

/* Unlinks index from its parent's child list. */
static void unlink_child(og_rocket *r, uint16_t index)
{
    og_component *c = &r->components[index];
    og_component *p = &r->components[c->parent];
    if (p->first_child == index) {
        p->first_child = c->next_sibling;
    } else {
        uint16_t k = p->first_child;
        while (k != OG_NONE && r->components[k].next_sibling != index)
            k = r->components[k].next_sibling;
        if (k != OG_NONE)
            r->components[k].next_sibling = c->next_sibling;
    }
    c->next_sibling = OG_NONE;
    c->parent = OG_NONE;
}

/* Links index under parent, before `before` (OG_NONE: last). before must be a child of parent. */
static void link_child(og_rocket *r, uint16_t index, uint16_t parent, uint16_t before)
{
    og_component *p = &r->components[parent];
    og_component *c = &r->components[index];
    c->parent = parent;
    if (p->first_child == OG_NONE || p->first_child == before) {
        c->next_sibling = p->first_child;
        p->first_child = index;
        return;
    }
    {
        uint16_t k = p->first_child;
        while (r->components[k].next_sibling != before && r->components[k].next_sibling != OG_NONE)
            k = r->components[k].next_sibling;
        c->next_sibling = r->components[k].next_sibling;
        r->components[k].next_sibling = index;
    }
}

static int is_child_of(const og_rocket *r, uint16_t child, uint16_t parent)
{
    return child < OG_MAX_COMPONENTS && r->components[child].kind != OG_KIND_NONE &&
           r->components[child].parent == parent;
}

/* Whether the text references of a component are built-in ones or valid in the design. */
static int texts_valid(const og_rocket *r, const og_component *c)
{
    return og_pool_text_valid(r, c->name) && og_pool_text_valid(r, c->material.name) &&
           (c->kind != OG_KIND_PARACHUTE || og_pool_text_valid(r, c->u.parachute.line_material.name));
}

og_status og_rocket_add(og_rocket *rocket, uint16_t parent, uint16_t before, const og_component *component,
                        uint16_t *index, og_error *err)
{
    uint16_t slot, first = 0;
    const og_component *p;
    const og_fin_point *outline = NULL;

    og_error_clear(err);
    if (!rocket || !component)
        return og_error_set(err, OG_ERR_INVALID, "no rocket or no component given");
    p = og_rocket_cget(rocket, parent);
    if (!p)
        return og_error_set(err, OG_ERR_NOT_FOUND, "parent %d is not in the design", (int)parent);
    if (before != OG_NONE && !is_child_of(rocket, before, parent))
        return og_error_set(err, OG_ERR_NOT_FOUND, "component %d is not a child of '%s'", (int)before,
                            og_rocket_text(rocket, p->name));
    if (!og_kind_allowed((og_kind)p->kind, (og_kind)component->kind))
        return og_error_set(err, OG_ERR_INVALID, "a %s cannot be placed in a %s",
                            og_kind_name((og_kind)component->kind), og_kind_name((og_kind)p->kind));
    if (!texts_valid(rocket, component))
        return og_error_set(err, OG_ERR_INVALID,
                            "the %s refers to text that is not this design's (copy it with og_rocket_add_from)",
                            og_kind_name((og_kind)component->kind));
    if (component->kind == OG_KIND_FREEFORM_FINS) {
        outline = og_pool_outline(rocket, &component->u.fins);
        if (!outline)
            return og_error_set(err, OG_ERR_INVALID,
                                "the free-form fin set's outline is not this design's (copy it with "
                                "og_rocket_add_from)");
    }
    for (slot = 1; slot < OG_MAX_COMPONENTS; slot++)
        if (rocket->components[slot].kind == OG_KIND_NONE)
            break;
    if (slot >= OG_MAX_COMPONENTS)
        return og_error_set(err, OG_ERR_FULL,
                            "the design holds %d components already: raise OG_MAX_COMPONENTS",
                            (int)OG_MAX_COMPONENTS);
    if (outline && component->u.fins.point_count > 0) {
        /* the new fin set's own copy of the outline */
        og_status st = og_pool_append_points(rocket, outline, component->u.fins.point_count, &first, err);
        if (st != OG_OK)
            return st;
    }
    rocket->components[slot] = *component;
    if (outline)
        rocket->components[slot].u.fins.point_first = first;
    rocket->components[slot].first_child = OG_NONE;
    link_child(rocket, slot, parent, before);
    rocket->count++;
    if (index)
        *index = slot;
    return OG_OK;
}

og_status og_rocket_add_from(og_rocket *rocket, uint16_t parent, uint16_t before, const og_rocket *from,
                             uint16_t from_index, uint16_t *index, og_error *err)
{
    const og_component *src = og_rocket_cget(from, from_index);
    og_component c;
    og_status st;
    uint16_t k;

    og_error_clear(err);
    if (!rocket || !src)
        return og_error_set(err, OG_ERR_NOT_FOUND, "no component %d to copy", (int)from_index);
    c = *src;
    if (from == rocket)
        return og_rocket_add(rocket, parent, before, &c, index, err);
    /* into another design: the component first, without its names and outline, then those */
    c.name = c.material.name = OG_TEXT_EMPTY;
    if (c.kind == OG_KIND_PARACHUTE)
        c.u.parachute.line_material.name = OG_TEXT_EMPTY;
    if (c.kind == OG_KIND_FREEFORM_FINS)
        c.u.fins.point_first = c.u.fins.point_count = 0;
    if ((st = og_rocket_add(rocket, parent, before, &c, &k, err)) != OG_OK)
        return st;
    {
        og_component *n = &rocket->components[k];
        og_text_ref *fields[3];
        const char *values[3];
        int nf = 2;
        fields[0] = &n->name;
        values[0] = og_rocket_text(from, src->name);
        fields[1] = &n->material.name;
        values[1] = og_rocket_text(from, src->material.name);
        if (n->kind == OG_KIND_PARACHUTE) {
            fields[2] = &n->u.parachute.line_material.name;
            values[2] = og_rocket_text(from, src->u.parachute.line_material.name);
            nf = 3;
        }
        st = og_pool_set_texts(rocket, fields, values, nf, err);
        if (st == OG_OK && n->kind == OG_KIND_FREEFORM_FINS) {
            int count;
            const og_fin_point *pts = og_rocket_fin_points(from, from_index, &count);
            st = pts ? og_rocket_set_fin_points(rocket, k, pts, count, err)
                     : og_error_set(err, OG_ERR_INVALID, "the outline of component %d is not valid", (int)from_index);
        }
    }
    if (st != OG_OK) {
        if (og_rocket_remove(rocket, k) != OG_OK)
            return OG_ERR_STATE; /* cannot happen: k was just added */
        return st;
    }
    if (index)
        *index = k;
    return OG_OK;
}

static void free_subtree(og_rocket *r, uint16_t index)
{
    uint16_t k = r->components[index].first_child;
    while (k != OG_NONE) {
        uint16_t next = r->components[k].next_sibling;
        free_subtree(r, k);
        k = next;
    }
    if (r->components[index].kind == OG_KIND_FREEFORM_FINS)
        og_pool_release_points(r, index);
    memset(&r->components[index], 0, sizeof r->components[index]);
    r->count--;
}

og_status og_rocket_remove(og_rocket *rocket, uint16_t index)
{
    int c, s;
    if (!og_rocket_cget(rocket, index))
        return OG_ERR_NOT_FOUND;
    if (index == OG_ROOT)
        return OG_ERR_INVALID;
    unlink_child(rocket, index);
    free_subtree(rocket, index);
    /* motors in mounts that no longer exist are dropped */
    for (c = 0; c < rocket->config_count; c++)
        for (s = 0; s < rocket->configs[c].slot_count; s++)
            if (rocket->configs[c].slots[s].mount != OG_NONE &&
                !og_rocket_cget(rocket, rocket->configs[c].slots[s].mount)) {
                og_motor_slot *sl = &rocket->configs[c].slots[s];
                sl->mount = OG_NONE;
                sl->manufacturer = sl->designation = sl->digest = OG_TEXT_EMPTY;
            }
    return OG_OK;
}

og_status og_rocket_move(og_rocket *rocket, uint16_t index, uint16_t parent, uint16_t before)
{
    uint16_t k;
    const og_component *c = og_rocket_cget(rocket, index);
    const og_component *p = og_rocket_cget(rocket, parent);

    if (!c || !p)
        return OG_ERR_NOT_FOUND;
    if (index == OG_ROOT || before == index)
        return OG_ERR_INVALID;
    if (before != OG_NONE && !is_child_of(rocket, before, parent))
        return OG_ERR_NOT_FOUND;
    for (k = parent; k != OG_NONE; k = rocket->components[k].parent)
        if (k == index)
            return OG_ERR_INVALID; /* into its own subtree */
    if (!og_kind_allowed((og_kind)p->kind, (og_kind)c->kind))
        return OG_ERR_INVALID;
    unlink_child(rocket, index);
    link_child(rocket, index, parent, before);
    return OG_OK;
}

uint16_t og_rocket_next(const og_rocket *rocket, uint16_t index, int *depth)
{
    const og_component *c = og_rocket_cget(rocket, index);
    if (!c)
        return OG_NONE;
    if (c->first_child != OG_NONE) {
        if (depth)
            (*depth)++;
        return c->first_child;
    }
    while (index != OG_NONE) {
        c = &rocket->components[index];
        if (c->next_sibling != OG_NONE)
            return c->next_sibling;
        index = c->parent;
        if (depth)
            (*depth)--;
    }
    return OG_NONE;
}

uint16_t og_rocket_find(const og_rocket *rocket, const char *name)
{
    uint16_t k;
    if (!rocket || !name)
        return OG_NONE;
    for (k = OG_ROOT; k != OG_NONE; k = og_rocket_next(rocket, k, NULL))
        if (strcmp(og_rocket_text(rocket, rocket->components[k].name), name) == 0)
            return k;
    return OG_NONE;
}

uint16_t og_rocket_stage_of(const og_rocket *rocket, uint16_t index)
{
    while (og_rocket_cget(rocket, index)) {
        if (rocket->components[index].kind == OG_KIND_STAGE)
            return index;
        index = rocket->components[index].parent;
    }
    return OG_NONE;
}

int og_rocket_stages(const og_rocket *rocket, uint16_t *stages, int max)
{
    int n = 0;
    uint16_t k;
    if (!rocket)
        return 0;
    for (k = rocket->components[OG_ROOT].first_child; k != OG_NONE; k = rocket->components[k].next_sibling) {
        if (rocket->components[k].kind != OG_KIND_STAGE)
            continue;
        if (stages && n < max)
            stages[n] = k;
        n++;
    }
    return n;
}

/* ==== names ======================================================================================== */

og_status og_rocket_set_name(og_rocket *rocket, uint16_t index, const char *name, og_error *err)
{
    og_component *c = og_rocket_get(rocket, index);
    og_error_clear(err);
    if (!c)
        return og_error_set(err, OG_ERR_NOT_FOUND, "component %d is not in the design", (int)index);
    if (index == OG_ROOT) {
        og_text_ref *const f[2] = { &c->name, &rocket->name };
        const char *const v[2] = { name, name };
        return og_pool_set_texts(rocket, f, v, 2, err);
    }
    return og_rocket_set_text(rocket, &c->name, name, err);
}

og_status og_rocket_set_material_name(og_rocket *rocket, uint16_t index, const char *name, og_error *err)
{
    og_component *c = og_rocket_get(rocket, index);
    og_error_clear(err);
    if (!c)
        return og_error_set(err, OG_ERR_NOT_FOUND, "component %d is not in the design", (int)index);
    return og_rocket_set_text(rocket, &c->material.name, name, err);
}

/* ==== configurations ================================================================================ */

og_status og_rocket_add_config(og_rocket *rocket, const char *id, int *config, og_error *err)
{
    og_config *c;
    og_status st;
    og_error_clear(err);
    if (!rocket)
        return og_error_set(err, OG_ERR_INVALID, "no design given");
    if (rocket->config_count >= OG_MAX_CONFIGS)
        return og_error_set(err, OG_ERR_FULL, "the design has %d motor configurations: raise OG_MAX_CONFIGS",
                            (int)OG_MAX_CONFIGS);
    c = &rocket->configs[rocket->config_count];
    memset(c, 0, sizeof *c);
    rocket->config_count++;
    if ((st = og_rocket_set_text(rocket, &c->id, id, err)) != OG_OK) {
        rocket->config_count--;
        return st;
    }
    if (config)
        *config = rocket->config_count - 1;
    if (rocket->default_config < 0)
        rocket->default_config = rocket->config_count - 1;
    return OG_OK;
}

og_status og_rocket_remove_config(og_rocket *rocket, int config)
{
    if (!rocket || config < 0 || config >= rocket->config_count)
        return OG_ERR_NOT_FOUND;
    memmove(&rocket->configs[config], &rocket->configs[config + 1],
            (size_t)(rocket->config_count - config - 1) * sizeof rocket->configs[0]);
    rocket->config_count--;
    memset(&rocket->configs[rocket->config_count], 0, sizeof rocket->configs[0]);
    if (rocket->default_config == config)
        rocket->default_config = rocket->config_count ? 0 : -1;
    else if (rocket->default_config > config)
        rocket->default_config--;
    return OG_OK;
}

og_status og_rocket_set_config_id(og_rocket *rocket, int config, const char *id, og_error *err)
{
    og_error_clear(err);
    if (!rocket || config < 0 || config >= rocket->config_count)
        return og_error_set(err, OG_ERR_NOT_FOUND, "configuration %d does not exist", config);
    return og_rocket_set_text(rocket, &rocket->configs[config].id, id, err);
}

og_status og_rocket_set_config_name(og_rocket *rocket, int config, const char *name, og_error *err)
{
    og_error_clear(err);
    if (!rocket || config < 0 || config >= rocket->config_count)
        return og_error_set(err, OG_ERR_NOT_FOUND, "configuration %d does not exist", config);
    return og_rocket_set_text(rocket, &rocket->configs[config].name, name, err);
}

static int is_mount(const og_component *c)
{
    if (c->kind == OG_KIND_BODY_TUBE)
        return c->u.body_tube.mount.is_mount;
    if (c->kind == OG_KIND_INNER_TUBE)
        return c->u.ring.mount.is_mount;
    return 0;
}

og_status og_rocket_set_motor(og_rocket *rocket, int config, uint16_t mount, const og_motor_slot *slot)
{
    og_config *c;
    const og_component *m;
    int s;
    if (!rocket || !slot || config < 0 || config >= rocket->config_count)
        return OG_ERR_INVALID;
    m = og_rocket_cget(rocket, mount);
    if (!m)
        return OG_ERR_NOT_FOUND;
    if (!is_mount(m))
        return OG_ERR_INVALID;
    if (!og_pool_text_valid(rocket, slot->manufacturer) || !og_pool_text_valid(rocket, slot->designation) ||
        !og_pool_text_valid(rocket, slot->digest))
        return OG_ERR_INVALID;
    c = &rocket->configs[config];
    for (s = 0; s < c->slot_count; s++)
        if (c->slots[s].mount == mount || c->slots[s].mount == OG_NONE)
            break;
    if (s == c->slot_count) {
        if (c->slot_count >= OG_MAX_MOUNTS)
            return OG_ERR_FULL;
        c->slot_count++;
    }
    c->slots[s] = *slot;
    c->slots[s].mount = mount;
    return OG_OK;
}

og_motor_slot *og_rocket_motor_slot(og_rocket *rocket, int config, uint16_t mount)
{
    int s;
    if (!rocket || config < 0 || config >= rocket->config_count || mount == OG_NONE)
        return NULL;
    for (s = 0; s < rocket->configs[config].slot_count; s++)
        if (rocket->configs[config].slots[s].mount == mount)
            return &rocket->configs[config].slots[s];
    return NULL;
}

og_status og_rocket_set_motor_names(og_rocket *rocket, int config, uint16_t mount, const char *manufacturer,
                                    const char *designation, const char *digest, og_error *err)
{
    og_motor_slot *sl = og_rocket_motor_slot(rocket, config, mount);
    og_error_clear(err);
    if (!sl)
        return og_error_set(err, OG_ERR_NOT_FOUND, "configuration %d holds no motor for component %d", config,
                            (int)mount);
    {
        og_text_ref *const f[3] = { &sl->manufacturer, &sl->designation, &sl->digest };
        const char *const v[3] = { manufacturer, designation, digest };
        return og_pool_set_texts(rocket, f, v, 3, err);
    }
}

/* ==== validation ==================================================================================== */

/* Each check names the field as the .ork element that holds it. */
static og_status bad(og_error *err, og_status status, const og_rocket *design, const og_component *c,
                     const char *field, const char *what, og_num value)
{
    if (err) {
        size_t n = 0;
        const char *f = field;
        og_error_set(err, status, "%s '%s': %s %s (is %g)", og_kind_name((og_kind)c->kind),
                     og_rocket_text(design, c->name), field, what, (double)value);
        while (*f && n + 1 < sizeof err->where)
            err->where[n++] = *f++;
        err->where[n] = '\0';
    }
    return status;
}

#define CHECK(cond, field, what, value)                                                        \
    do {                                                                                       \
        if (!(cond))                                                                           \
            return bad(err, OG_ERR_RANGE, design, c, field, what, (og_num)(value));            \
    } while (0)

static int finite_nonneg(og_real v)
{
    return isfinite(v) && v >= 0;
}

static og_status check_shoulder(const og_rocket *design, const og_component *c, const og_shoulder *s,
                                const char *which, og_error *err)
{
    (void)which;
    CHECK(finite_nonneg(s->length), "shoulderlength", "must be a length of 0 or more", s->length);
    if (s->length > 0) {
        CHECK(finite_nonneg(s->radius), "shoulderradius", "must be 0 or more", s->radius);
        CHECK(finite_nonneg(s->thickness) && s->thickness <= s->radius, "shoulderthickness",
              "must be between 0 and the shoulder radius", s->thickness);
    }
    return OG_OK;
}

static og_status check_packed(const og_rocket *design, const og_component *c, const og_packed *p, og_error *err)
{
    CHECK(finite_nonneg(p->length), "packedlength", "must be 0 or more", p->length);
    CHECK(finite_nonneg(p->radius), "packedradius", "must be 0 or more", p->radius);
    CHECK(finite_nonneg(p->radial_position), "radialposition", "must be 0 or more", p->radial_position);
    CHECK(isfinite(p->radial_direction), "radialdirection", "must be finite", p->radial_direction);
    return OG_OK;
}

static og_status check_deploy(const og_rocket *design, const og_component *c, const og_deployment *d,
                              og_error *err)
{
    CHECK(finite_nonneg(d->delay), "deploydelay", "must be 0 s or more", d->delay);
    CHECK(isfinite(d->altitude), "deployaltitude", "must be finite", d->altitude);
    return OG_OK;
}

/* Free-form outline: starts at (0,0), ends on the root line, no point below the root, no point
 * ahead of the root's leading edge or behind its trailing edge at the root line, no crossing edges. */
static og_status check_freeform(const og_rocket *design, const og_component *c, const og_fin_point *pt,
                                og_error *err)
{
    const og_fins *f = &c->u.fins;
    int n = f->point_count, i, j;
    og_real root_end;

    CHECK(n >= 3 && n <= OG_MAX_FIN_POINTS, "finpoints", "must have 3 to OG_MAX_FIN_POINTS points", n);
    for (i = 0; i < n; i++) {
        CHECK(isfinite(pt[i].x) && isfinite(pt[i].y), "finpoints", "must be finite", i);
        CHECK(pt[i].y >= 0, "finpoints", "must not go below the root (point index)", i);
    }
    CHECK(pt[0].x == 0 && pt[0].y == 0, "finpoints", "must start at (0,0); first x", pt[0].x);
    CHECK(pt[n - 1].y == 0, "finpoints", "must end on the root line; last y", pt[n - 1].y);
    root_end = pt[n - 1].x;
    CHECK(root_end > 0, "finpoints", "root chord must be positive", root_end);
    for (i = 1; i < n - 1; i++)
        if (pt[i].y == 0)
            CHECK(pt[i].x > 0 && pt[i].x < root_end, "finpoints",
                  "has a point on the root outside the root chord (point index)", i);
    /* segments must not cross (adjacent ones share an end point) */
    for (i = 0; i < n - 1; i++)
        for (j = i + 2; j < n - 1; j++) {
            og_num ax = pt[i].x, ay = pt[i].y, bx = pt[i + 1].x, by = pt[i + 1].y;
            og_num cx = pt[j].x, cy = pt[j].y, dx = pt[j + 1].x, dy = pt[j + 1].y;
            og_num d1 = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
            og_num d2 = (bx - ax) * (dy - ay) - (by - ay) * (dx - ax);
            og_num d3 = (dx - cx) * (ay - cy) - (dy - cy) * (ax - cx);
            og_num d4 = (dx - cx) * (by - cy) - (dy - cy) * (bx - cx);
            CHECK(!(((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))),
                  "finpoints", "has edges that cross (segment index)", i);
        }
    return OG_OK;
}

og_status og_component_validate(const og_rocket *design, const og_component *c, og_error *err)
{
    og_error_clear(err);
    if (!c || (unsigned)c->kind - 1u >= (unsigned)OG_KIND_COUNT - 1u)
        return og_error_set(err, OG_ERR_INVALID, "not a component");
    if (!texts_valid(design, c))
        return og_error_set(err, OG_ERR_INVALID, "%s: a name refers to text that is not in the design",
                            og_kind_name((og_kind)c->kind));
    CHECK(isfinite(c->axial_offset), "axialoffset", "must be finite", c->axial_offset);
    CHECK((unsigned)c->axial_method <= (unsigned)OG_AXIAL_ABSOLUTE, "axialoffset",
          "has an unknown method", (int)c->axial_method);
    CHECK(finite_nonneg(c->material.density), "material", "density must be 0 or more", c->material.density);
    CHECK((unsigned)c->finish < (unsigned)OG_FINISH_COUNT, "finish", "is unknown", (int)c->finish);
    if (c->override.mass_enabled)
        CHECK(finite_nonneg(c->override.mass), "overridemass", "must be 0 kg or more", c->override.mass);
    if (c->override.cg_enabled)
        CHECK(isfinite(c->override.cg), "overridecg", "must be finite", c->override.cg);
    if (c->override.cd_enabled)
        CHECK(finite_nonneg(c->override.cd), "overridecd", "must be 0 or more", c->override.cd);

    switch (c->kind) {
    case OG_KIND_STAGE:
        CHECK(finite_nonneg(c->u.stage.separation_delay), "separationdelay", "must be 0 s or more",
              c->u.stage.separation_delay);
        break;
    case OG_KIND_NOSE_CONE:
    case OG_KIND_TRANSITION: {
        const og_transition *t = &c->u.transition;
        og_status st;
        og_real rmax = t->fore_radius > t->aft_radius ? t->fore_radius : t->aft_radius;
        CHECK((unsigned)t->shape < (unsigned)OG_SHAPE_COUNT, "shape", "is unknown", (int)t->shape);
        CHECK(t->length > 0 && isfinite(t->length), "length", "must be positive", t->length);
        CHECK(finite_nonneg(t->fore_radius), "foreradius", "must be 0 or more", t->fore_radius);
        CHECK(finite_nonneg(t->aft_radius), "aftradius", "must be 0 or more", t->aft_radius);
        CHECK(isfinite(t->shape_parameter) && t->shape_parameter >= 0 &&
                  t->shape_parameter <= (t->shape == OG_SHAPE_HAACK ? (og_real)(1.0 / 3.0) + (og_real)1e-6 : 1),
              "shapeparameter", "must be within the shape's range (0..1, Haack 0..1/3)", t->shape_parameter);
        if (!t->filled)
            CHECK(finite_nonneg(t->thickness) && t->thickness <= rmax, "thickness",
                  "must be between 0 and the largest radius", t->thickness);
        st = check_shoulder(design, c, &t->fore_shoulder, "fore", err);
        if (st)
            return st;
        st = check_shoulder(design, c, &t->aft_shoulder, "aft", err);
        if (st)
            return st;
        break;
    }
    case OG_KIND_BODY_TUBE: {
        const og_body_tube *b = &c->u.body_tube;
        CHECK(b->length > 0 && isfinite(b->length), "length", "must be positive", b->length);
        CHECK(b->outer_radius > 0 && isfinite(b->outer_radius), "radius", "must be positive", b->outer_radius);
        if (!b->filled)
            CHECK(finite_nonneg(b->thickness) && b->thickness <= b->outer_radius, "thickness",
                  "must be between 0 and the radius", b->thickness);
        CHECK(finite_nonneg(b->mount.overhang) || b->mount.overhang < 0, "overhang", "must be finite",
              b->mount.overhang);
        break;
    }
    case OG_KIND_TRAPEZOID_FINS:
    case OG_KIND_ELLIPTICAL_FINS:
    case OG_KIND_FREEFORM_FINS: {
        const og_fins *f = &c->u.fins;
        CHECK(f->count >= 1 && f->count <= 8, "fincount", "must be 1 to 8", f->count);
        CHECK(finite_nonneg(f->thickness), "thickness", "must be 0 or more", f->thickness);
        CHECK(isfinite(f->cant) && og_fabs(f->cant) <= OG_PI / 12.0 + 1e-9, "cant", "must be within +-15 deg (rad)",
              f->cant);
        CHECK(isfinite(f->rotation), "rotation", "must be finite", f->rotation);
        CHECK(finite_nonneg(f->fillet_radius), "filletradius", "must be 0 or more", f->fillet_radius);
        CHECK(finite_nonneg(f->tab_height) && finite_nonneg(f->tab_length), "tabheight",
              "and tablength must be 0 or more", f->tab_height);
        if (c->kind == OG_KIND_FREEFORM_FINS) {
            og_fin_geometry g;
            const og_fin_point *pt = og_pool_outline(design, f);
            og_status st;
            if (!pt)
                return bad(err, OG_ERR_INVALID, design, c, "finpoints", "refer to points not in the design; points",
                           f->point_count);
            st = check_freeform(design, c, pt, err);
            if (st)
                return st;
            /* an outline can pass every rule above and still hold no fin, all of it on the root
             * line: the aerodynamics need an area and a span (og_model_compile would refuse it) */
            CHECK(og_fin_geometry_compute((og_kind)c->kind, f, pt, &g) == OG_OK, "finpoints",
                  "must enclose an area, a point off the root line (span 0); points", f->point_count);
            return OG_OK;
        }
        CHECK(f->root_chord > 0 && isfinite(f->root_chord), "rootchord", "must be positive", f->root_chord);
        CHECK(f->height > 0 && isfinite(f->height), "height", "must be positive", f->height);
        if (c->kind == OG_KIND_TRAPEZOID_FINS) {
            CHECK(finite_nonneg(f->tip_chord), "tipchord", "must be 0 or more", f->tip_chord);
            CHECK(isfinite(f->sweep_length), "sweeplength", "must be finite", f->sweep_length);
        }
        break;
    }
    case OG_KIND_TUBE_FINS: {
        const og_tube_fins *t = &c->u.tube_fins;
        CHECK(t->count >= 1 && t->count <= 32, "fincount", "must be 1 to 32", t->count);
        CHECK(t->length > 0 && isfinite(t->length), "length", "must be positive", t->length);
        CHECK(t->outer_radius > 0 && isfinite(t->outer_radius), "radius", "must be positive", t->outer_radius);
        CHECK(finite_nonneg(t->thickness) && t->thickness <= t->outer_radius, "thickness",
              "must be between 0 and the radius", t->thickness);
        break;
    }
    case OG_KIND_LAUNCH_LUG: {
        const og_launch_lug *l = &c->u.launch_lug;
        CHECK(l->outer_radius > 0 && isfinite(l->outer_radius), "radius", "must be positive", l->outer_radius);
        CHECK(finite_nonneg(l->thickness) && l->thickness <= l->outer_radius, "thickness",
              "must be between 0 and the radius", l->thickness);
        CHECK(l->length > 0 && isfinite(l->length), "length", "must be positive", l->length);
        CHECK(l->instances >= 1 && l->instances <= 64, "instancecount", "must be 1 to 64", l->instances);
        CHECK(finite_nonneg(l->separation), "instanceseparation", "must be 0 or more", l->separation);
        break;
    }
    case OG_KIND_RAIL_BUTTON: {
        const og_rail_button *b = &c->u.rail_button;
        CHECK(b->outer_diameter > 0 && isfinite(b->outer_diameter), "outerdiameter", "must be positive",
              b->outer_diameter);
        CHECK(finite_nonneg(b->inner_diameter) && b->inner_diameter <= b->outer_diameter, "innerdiameter",
              "must be between 0 and the outer diameter", b->inner_diameter);
        CHECK(b->height > 0 && isfinite(b->height), "height", "must be positive", b->height);
        CHECK(finite_nonneg(b->base_height) && finite_nonneg(b->flange_height) &&
                  b->base_height + b->flange_height <= b->height,
              "baseheight", "and flangeheight must fit within the height; base", b->base_height);
        CHECK(finite_nonneg(b->screw_height), "screwheight", "must be 0 or more", b->screw_height);
        CHECK(b->instances >= 1 && b->instances <= 64, "instancecount", "must be 1 to 64", b->instances);
        CHECK(finite_nonneg(b->separation), "instanceseparation", "must be 0 or more", b->separation);
        break;
    }
    case OG_KIND_INNER_TUBE:
    case OG_KIND_TUBE_COUPLER:
    case OG_KIND_CENTERING_RING:
    case OG_KIND_BULKHEAD:
    case OG_KIND_ENGINE_BLOCK: {
        const og_ring *r = &c->u.ring;
        CHECK(finite_nonneg(r->length) && (r->length > 0 || c->kind != OG_KIND_INNER_TUBE), "length",
              "must be positive", r->length);
        CHECK(finite_nonneg(r->outer_radius), "outerradius", "must be 0 or more", r->outer_radius);
        if (r->uses_thickness && !r->outer_auto)
            CHECK(finite_nonneg(r->thickness) && r->thickness <= r->outer_radius, "thickness",
                  "must be between 0 and the outer radius", r->thickness);
        else if (r->uses_thickness)
            CHECK(finite_nonneg(r->thickness), "thickness", "must be 0 or more", r->thickness);
        if (!r->uses_thickness && !r->inner_auto && !r->outer_auto)
            CHECK(finite_nonneg(r->inner_radius) && r->inner_radius <= r->outer_radius, "innerradius",
                  "must be between 0 and the outer radius", r->inner_radius);
        else if (!r->uses_thickness)
            CHECK(finite_nonneg(r->inner_radius), "innerradius", "must be 0 or more", r->inner_radius);
        CHECK(finite_nonneg(r->radial_position), "radialposition", "must be 0 or more", r->radial_position);
        CHECK(r->instances >= 1 && r->instances <= 64, "instancecount", "must be 1 to 64", r->instances);
        CHECK(finite_nonneg(r->separation), "instanceseparation", "must be 0 or more", r->separation);
        CHECK((unsigned)r->cluster < (unsigned)OG_CLUSTER_COUNT, "clusterconfiguration", "is unknown",
              (int)r->cluster);
        CHECK(r->cluster_scale > 0 && isfinite(r->cluster_scale), "clusterscale", "must be positive",
              r->cluster_scale);
        CHECK(isfinite(r->mount.overhang), "overhang", "must be finite", r->mount.overhang);
        CHECK(finite_nonneg(r->mount.ignition_delay), "ignitiondelay", "must be 0 s or more",
              r->mount.ignition_delay);
        break;
    }
    case OG_KIND_MASS: {
        og_status st = check_packed(design, c, &c->u.mass.packed, err);
        if (st)
            return st;
        CHECK(finite_nonneg(c->u.mass.mass), "mass", "must be 0 kg or more", c->u.mass.mass);
        break;
    }
    case OG_KIND_SHOCK_CORD: {
        og_status st = check_packed(design, c, &c->u.shock_cord.packed, err);
        if (st)
            return st;
        CHECK(finite_nonneg(c->u.shock_cord.cord_length), "cordlength", "must be 0 or more",
              c->u.shock_cord.cord_length);
        break;
    }
    case OG_KIND_PARACHUTE: {
        const og_parachute *p = &c->u.parachute;
        og_status st = check_packed(design, c, &p->packed, err);
        if (st)
            return st;
        CHECK(finite_nonneg(p->diameter), "diameter", "must be 0 or more", p->diameter);
        if (!p->cd_auto)
            CHECK(finite_nonneg(p->cd), "cd", "must be 0 or more", p->cd);
        CHECK(p->line_count >= 0 && p->line_count <= 64, "linecount", "must be 0 to 64", p->line_count);
        CHECK(finite_nonneg(p->line_length), "linelength", "must be 0 or more", p->line_length);
        CHECK(finite_nonneg(p->line_material.density), "linematerial", "density must be 0 or more",
              p->line_material.density);
        CHECK(finite_nonneg(p->spill_hole_diameter) && p->spill_hole_diameter <= p->diameter,
              "spillholediameter", "must be between 0 and the canopy diameter", p->spill_hole_diameter);
        return check_deploy(design, c, &p->deploy, err);
    }
    case OG_KIND_STREAMER: {
        const og_streamer *s = &c->u.streamer;
        og_status st = check_packed(design, c, &s->packed, err);
        if (st)
            return st;
        CHECK(finite_nonneg(s->strip_length), "striplength", "must be 0 or more", s->strip_length);
        CHECK(finite_nonneg(s->strip_width), "stripwidth", "must be 0 or more", s->strip_width);
        if (!s->cd_auto)
            CHECK(finite_nonneg(s->cd), "cd", "must be 0 or more", s->cd);
        return check_deploy(design, c, &s->deploy, err);
    }
    case OG_KIND_ROCKET:
    case OG_KIND_NONE:
    case OG_KIND_COUNT:
        break;
    }
    return OG_OK;
}

og_status og_rocket_validate(const og_rocket *rocket, og_error *err)
{
    uint16_t k;
    int visited = 0, stages;
    og_error_clear(err);
    if (!rocket || rocket->components[OG_ROOT].kind != OG_KIND_ROCKET)
        return og_error_set(err, OG_ERR_INVALID, "not an initialised design (call og_rocket_init)");
    stages = og_rocket_stages(rocket, NULL, 0);
    if (stages < 1)
        return og_error_set(err, OG_ERR_INVALID, "the design has no stage");
    if (stages > OG_MAX_STAGES)
        return og_error_set(err, OG_ERR_FULL, "the design has %d stages: raise OG_MAX_STAGES (%d)", stages,
                            (int)OG_MAX_STAGES);
    if (og_pool_check(rocket, err) != OG_OK)
        return OG_ERR_INVALID;
    for (k = OG_ROOT; k != OG_NONE && visited <= OG_MAX_COMPONENTS; k = og_rocket_next(rocket, k, NULL)) {
        const og_component *c = &rocket->components[k];
        og_status st;
        visited++;
        if (k != OG_ROOT) {
            const og_component *p = og_rocket_cget(rocket, c->parent);
            if (!p || !og_kind_allowed((og_kind)p->kind, (og_kind)c->kind)) {
                og_error_set(err, OG_ERR_INVALID, "%s '%s' cannot be placed where it is",
                             og_kind_name((og_kind)c->kind), og_rocket_text(rocket, c->name));
                if (err)
                    err->component = k;
                return OG_ERR_INVALID;
            }
            st = og_component_validate(rocket, c, err);
            if (st) {
                if (err)
                    err->component = k;
                return st;
            }
        }
    }
    if (visited != rocket->count)
        return og_error_set(err, OG_ERR_INVALID, "the tree's links are broken (%d reachable of %d)", visited,
                            (int)rocket->count);
    return OG_OK;
}
